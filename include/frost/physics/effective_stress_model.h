#pragma once

#include <frost/base/columns.h>

#include <deal.II/base/point.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <utility>
#include <vector>

namespace dealii
{
  class TimerOutput;
}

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
      dealii::Point<dim>     position;                    ///< where the point is (m)
    };


    /**
     * What a point carries for its stress model from step to step (mpm::PropertyLayout::rve and
     * ::deformation_history): it migrates, is checkpointed and is written out with the point, so
     * that a model that changes per point (the DEM RVE where needed) keeps no per-point state of
     * its own. A model without such state leaves it as it is.
     */
    template <int dim>
    struct PointHistory
    {
      /// 1 if a DEM RVE gives the point's effective stress, 0 if a continuum law does.
      double rve = 0;
      /// The sum of the increments a DEM RVE at the point would have been driven by since the
      /// start: dt grad v_s with the thermal strain taken out (Eq. 51).
      dealii::Tensor<2, dim> deformation;
      /// The ice saturation S_c at the point's last stress update (a continuum law's ice
      /// expansion follows its change).
      double ice_saturation = 0;
    };


    /// A point whose model failed in the last update: its id, what failed ("RVE") and why.
    struct PointFailure
    {
      unsigned long long id;
      std::string        subject;
      std::string        reason;
    };


    /**
     * The interface of an effective-stress model (doc/architecture.md, "Stress models as
     * plugins"). A model is called once per step for all local points of the materials that use it
     * (never once per point), so that it can run its points in parallel, as the DEM RVE pool does.
     * Models are created by name from the registry (stress_model_registry.h); the members after
     * p_wave_modulus() have defaults for a law without state of its own (linear thermo-elastic),
     * and a model with state (the DEM RVE) overrides them.
     *
     * Collective members (marked so) are called on every rank, with the rank's points (possibly
     * none), so a model may exchange data between ranks there.
     */
    template <int dim>
    class EffectiveStressModel
    {
    public:
      virtual ~EffectiveStressModel() = default;

      /**
       * Collective. Advances the effective stress (tension positive) of the points @p ids by
       * their increments, and their @p histories as the model keeps them. The four vectors have
       * one entry per point.
       */
      virtual void
      update_stresses(const std::vector<unsigned long long>        &ids,
                      const std::vector<StressIncrement<dim>>      &increments,
                      std::vector<dealii::SymmetricTensor<2, dim>> &stresses,
                      std::vector<PointHistory<dim>>               &histories) = 0;

      /**
       * Collective. The effective stress the model starts the points @p ids from; @p points give
       * their positions, temperatures and ice saturations (no increments). The default keeps
       * what @p stresses holds (the points' initial stress); a model with its own state (the DEM
       * RVE) returns that state's stress, so that points and model start consistent.
       */
      virtual void
      initial_stresses(const std::vector<unsigned long long>        &ids,
                       const std::vector<StressIncrement<dim>>      &points,
                       std::vector<dealii::SymmetricTensor<2, dim>> &stresses,
                       std::vector<PointHistory<dim>>               &histories)
      {
        (void)ids;
        (void)points;
        (void)stresses;
        (void)histories;
      }

      /**
       * Collective. Points were split (adaptive refinement): each pair is (source, child), the
       * same list on every rank, sorted by child. A child continues from a copy of the source's
       * state in the model (its RVE); a source of which the model keeps nothing leaves the child
       * without state as well. The default, for a law without state of its own, does nothing:
       * the child's copy of the parent's point properties is its whole state.
       */
      virtual void
      copy_states(const std::vector<std::pair<unsigned long long, unsigned long long>> &pairs)
      {
        (void)pairs;
      }

      /// Collective. The points @p ids are gone (merged into others): the model forgets what it
      /// keeps of them. The same list on every rank.
      virtual void
      forget_states(const std::vector<unsigned long long> &ids)
      {
        (void)ids;
      }

      /// Largest constrained (p-wave) modulus the model can show, for the critical time step.
      virtual double
      p_wave_modulus() const = 0;

      /// The name the registry knows the model by.
      virtual std::string
      name() const = 0;

      /// Points whose model failed in the last update_stresses() (the same list on every rank,
      /// sorted by id). They keep their previous stress.
      virtual const std::vector<PointFailure> &
      new_failures() const
      {
        static const std::vector<PointFailure> none;
        return none;
      }

      /// Whether the run goes on after a failure (the points keep their last stress), or stops
      /// with a checkpoint.
      virtual bool
      continues_after_failure() const
      {
        return false;
      }

      /// What the stop message adds after naming the checkpoint: what the checkpoint holds of the
      /// failed points, and how to go on instead.
      virtual std::string
      failure_note() const
      {
        return {};
      }

      /// Collective. Marks the start of a run (its summary counts from here) and times the
      /// model's own work as sections of @p timer (nullptr: not timed).
      virtual void
      start_run(dealii::TimerOutput *timer)
      {
        (void)timer;
      }

      /// Stops timing (a run that ends or stops: the timer goes away).
      virtual void
      stop_timing()
      {
      }

      /// What the progress line adds for the model, e.g. "RVEs 1234" (the same on every rank; ""
      /// for nothing).
      virtual std::string
      progress_note() const
      {
        return {};
      }

      /// The model's own record, one row per probe interval, e.g. "rves.csv"; "" if it keeps
      /// none.
      virtual std::string
      record_file() const
      {
        return {};
      }

      /// The CSV header of the record after the time column.
      virtual std::string
      record_header() const
      {
        return {};
      }

      /// Collective. The row of the record after the time column (the same on every rank).
      virtual std::string
      record_row() const
      {
        return {};
      }

      /// Collective. Lines for the run's final report (@p wall_seconds: the run's wall time),
      /// each ending in a newline; "" for none.
      virtual std::string
      summary(double wall_seconds) const
      {
        (void)wall_seconds;
        return {};
      }

      /// Writes the microstructure of point @p id to files PREFIX_*.csv if this rank holds it;
      /// returns whether it did (not collective).
      virtual bool
      write_snapshot(unsigned long long id, const std::string &prefix) const
      {
        (void)id;
        (void)prefix;
        return false;
      }

      /// The model's state on this rank, as bytes for a checkpoint ("" for a law without state).
      virtual std::string
      serialize() const
      {
        return {};
      }

      /// Collective. Restores what serialize() wrote on this rank; throws std::runtime_error on
      /// data the model cannot have written.
      virtual void
      deserialize(const std::string &bytes);

      /**
       * Collective. Writes the model's state on this rank as columns under @p prefix (an HDF5
       * checkpoint: doc/checkpoints.md). The default stores serialize()'s bytes as the column
       * PREFIX + "bytes"; a model with a large state writes its fields as columns of their own.
       */
      virtual void
      save(ColumnWriter &out, const std::string &prefix) const;

      /// Collective. Restores what save() wrote; throws std::runtime_error on data the model
      /// cannot have written.
      virtual void
      load(ColumnReader &in, const std::string &prefix);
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
                      std::vector<dealii::SymmetricTensor<2, dim>> &stresses,
                      std::vector<PointHistory<dim>>               &histories) override;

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
