#include <frost/physics/effective_stress_model.h>
#include <frost/physics/material_parameters.h>
#include <frost/physics/stress_model_registry.h>

#include <deal.II/base/exceptions.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace frost
{
  namespace physics
  {
    template <int dim>
    void
    EffectiveStressModel<dim>::deserialize(const std::string &bytes)
    {
      if (!bytes.empty())
        throw std::runtime_error("the model '" + name() + "' keeps no state, but the checkpoint " +
                                 "holds " + std::to_string(bytes.size()) + " bytes of it");
    }


    template <int dim>
    void
    EffectiveStressModel<dim>::save(ColumnWriter &out, const std::string &prefix) const
    {
      out.write(prefix + "bytes", serialize(), 1);
    }


    template <int dim>
    void
    EffectiveStressModel<dim>::load(ColumnReader &in, const std::string &prefix)
    {
      const auto bytes = in.read<char>(prefix + "bytes");
      deserialize(std::string(bytes.begin(), bytes.end()));
    }


    template <int dim>
    LinearThermoElastic<dim>::LinearThermoElastic(const double lambda,
                                                  const double shear_modulus,
                                                  const double beta_s)
        : lambda(lambda)
        , G(shear_modulus)
        , beta_s(beta_s)
    {
      AssertThrow(shear_modulus > 0 && lambda + 2 * shear_modulus > 0,
                  dealii::ExcMessage("Linear thermo-elastic model: need G > 0 and "
                                     "lambda + 2 G > 0."));
    }


    template <int dim>
    void
    LinearThermoElastic<dim>::update_stresses(
        const std::vector<unsigned long long>        &ids,
        const std::vector<StressIncrement<dim>>      &increments,
        std::vector<dealii::SymmetricTensor<2, dim>> &stresses,
        std::vector<PointHistory<dim>>               &histories)
    {
      (void)ids;
      (void)histories;
      AssertDimension(ids.size(), increments.size());
      AssertDimension(ids.size(), stresses.size());
      const double thermal = beta_s * (3 * lambda + 2 * G);
      for (std::size_t k = 0; k < increments.size(); ++k)
      {
        const dealii::Tensor<2, dim>   &L       = increments[k].velocity_gradient_increment;
        const auto                      de      = dealii::symmetrize(L);
        const dealii::Tensor<2, dim>    W       = 0.5 * (L - dealii::transpose(L));
        const dealii::Tensor<2, dim>    s       = stresses[k];
        const dealii::Tensor<2, dim>    jaumann = W * s - s * W;
        dealii::SymmetricTensor<2, dim> ds =
            lambda * dealii::trace(de) * dealii::unit_symmetric_tensor<dim>() + 2 * G * de -
            thermal * increments[k].temperature_increment * dealii::unit_symmetric_tensor<dim>();
        stresses[k] += ds + dealii::symmetrize(jaumann);
      }
    }

    template class EffectiveStressModel<2>;
    template class EffectiveStressModel<3>;
    template class LinearThermoElastic<2>;
    template class LinearThermoElastic<3>;
  } // namespace physics
} // namespace frost


FROST_REGISTER_STRESS_MODEL(
    "linear thermo-elastic",
    "linear thermo-elasticity (Lame lambda, Shear modulus).",
    [](const frost::physics::StressModelContext &c)
    {
      return std::make_unique<frost::physics::LinearThermoElastic<2>>(c.material.lame_lambda,
                                                                      c.material.shear_modulus,
                                                                      c.material.phases.beta_s);
    },
    [](const frost::physics::StressModelContext &c)
    {
      return std::make_unique<frost::physics::LinearThermoElastic<3>>(c.material.lame_lambda,
                                                                      c.material.shear_modulus,
                                                                      c.material.phases.beta_s);
    })
