#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <vector>

namespace frost
{
  namespace physics
  {
    /// What a material point hands its effective-stress model each step (doc/architecture.md, "One
    /// step of the MPM scene").
    template <int dim>
    struct StressIncrement
    {
      dealii::Tensor<2, dim> velocity_gradient_increment; ///< dt grad v_s
      double                 temperature_increment = 0;   ///< Delta T (C)
      double                 temperature           = 0;   ///< T after the step (C)
      double                 ice_saturation        = 0;   ///< S_c after the step
    };

    /**
     * The effective-stress model of a material. It is called once per step for all local points of
     * the material (never once per point), so that a model can run its points in parallel: the DEM
     * RVE pool does.
     */
    template <int dim>
    class EffectiveStressModel
    {
    public:
      virtual ~EffectiveStressModel() = default;

      /**
       * Advances the effective stress (tension positive) of the points @p ids by their increments.
       * The three vectors have one entry per point.
       */
      virtual void
      update_stresses(const std::vector<unsigned long long>        &ids,
                      const std::vector<StressIncrement<dim>>      &increments,
                      std::vector<dealii::SymmetricTensor<2, dim>> &stresses) = 0;

      /**
       * The effective stress the model starts the points @p ids from. The default keeps what
       * @p stresses holds (the points' initial stress); a model with its own state (the DEM RVE)
       * returns that state's stress, so that points and model start consistent.
       */
      virtual void
      initial_stresses(const std::vector<unsigned long long>        &ids,
                       std::vector<dealii::SymmetricTensor<2, dim>> &stresses)
      {
        (void)ids;
        (void)stresses;
      }

      /// Largest constrained (p-wave) modulus the model can show, for the critical time step.
      virtual double
      p_wave_modulus() const = 0;

      virtual std::string
      name() const = 0;
    };


    /**
     * Linear thermo-elasticity in rate form:
     * sigma' += lambda tr(de) I + 2 G de - beta_s (3 lambda + 2 G) dT I + (W sigma' - sigma' W),
     * with de = sym(dt grad v), W = skew(dt grad v) (the Jaumann terms keep the update objective).
     * The thermal coefficient beta_s (3 lambda + 2 G) is that of the paper's analytical solution
     * (doc/paper_notes.md): plane strain with the out-of-plane thermal strain restrained.
     */
    template <int dim>
    class LinearThermoElastic final : public EffectiveStressModel<dim>
    {
    public:
      LinearThermoElastic(double lambda, double shear_modulus, double beta_s);

      void
      update_stresses(const std::vector<unsigned long long>        &ids,
                      const std::vector<StressIncrement<dim>>      &increments,
                      std::vector<dealii::SymmetricTensor<2, dim>> &stresses) override;

      double
      p_wave_modulus() const override
      {
        return lambda + 2 * G;
      }

      std::string
      name() const override
      {
        return "linear thermo-elastic";
      }

    private:
      double lambda, G, beta_s;
    };
  } // namespace physics
} // namespace frost
