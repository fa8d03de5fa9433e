#pragma once

#include <frost/coupling/rve_pool.h>
#include <frost/physics/dem_rve_parameters.h>
#include <frost/physics/effective_stress_model.h>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace frost
{
  template <int dim>
  class Expression;

  namespace coupling
  {
    /// What the promotions of a run amount to (the same on every rank).
    struct PromotionStatistics
    {
      std::uint64_t n_points = 0; ///< points of the model in the last call
      std::uint64_t n_rves   = 0; ///< points with their RVE
      std::uint64_t at_start = 0; ///< of which promoted at the start (no history)
      std::uint64_t promoted = 0; ///< promoted later, since start_run()
      /// |sigma_RVE - sigma_continuum| (Frobenius norm, Pa) at the later promotions: mean and
      /// largest, and the point of the largest.
      double             mean_jump = 0, max_jump = 0;
      unsigned long long max_jump_id = 0;
    };


    /**
     * The effective-stress model 'DEM RVE where needed' (issue 18, doc/coupling.md): a point runs
     * a linear thermo-elastic law with ice expansion, whose tangent and ice stress are measured
     * on its own packing (as the pool measures its stiffness), until a criterion of 'DEM
     * RVE/Where needed' fires at it or near it. It is then promoted, once and for good, to a DEM
     * RVE of the pool, started from the same packing and driven through the point's accumulated
     * deformation (its physics::PointHistory), so that the RVE starts from the point's history.
     * Only promoted points cost DEM work or memory: the pool holds, steps, balances, checkpoints
     * and reports their RVEs alone.
     *
     * The point's history (whether it has its RVE, its accumulated deformation) travels with the
     * point; the model keeps only its statistics, so a restart and a migration need nothing
     * more than the pool's.
     */
    class RveWhereNeeded final : public physics::EffectiveStressModel<2>
    {
    public:
      RveWhereNeeded(std::unique_ptr<RvePool> pool, const physics::PromotionParameters &where);

      ~RveWhereNeeded() override;

      void
      update_stresses(const std::vector<unsigned long long>          &ids,
                      const std::vector<physics::StressIncrement<2>> &increments,
                      std::vector<dealii::SymmetricTensor<2, 2>>     &stresses,
                      std::vector<physics::PointHistory<2>>          &histories) override;

      /// Points whose criterion fires at the start take their RVE as the packing is (no
      /// history): a scene promoted everywhere at the start is the all-DEM scene.
      void
      initial_stresses(const std::vector<unsigned long long>          &ids,
                       const std::vector<physics::StressIncrement<2>> &points,
                       std::vector<dealii::SymmetricTensor<2, 2>>     &stresses,
                       std::vector<physics::PointHistory<2>>          &histories) override;

      /// The larger of the RVEs' and the continuum laws' constrained moduli.
      double
      p_wave_modulus() const override;

      std::string
      name() const override
      {
        return "DEM RVE where needed";
      }

      /// The continuum law of the points whose RVE would start from packing @p k: its tangent.
      const ElasticTangent &
      tangent(const unsigned int k) const
      {
        return tangents[k];
      }

      /// The continuum law of packing @p k: the stress of its ice per unit S_c (xx, yy, xy).
      const std::array<double, 3> &
      ice_stress(const unsigned int k) const
      {
        return ice_stresses[k];
      }

      /**
       * The continuum law's shear softening for packing @p k: its shear stiffness 2 G_0 (of the
       * tangent: the mean of its pure- and simple-shear terms) falls to 2 G_0 / (1 + gamma /
       * gamma_r) at the accumulated shear strain gamma. gamma_r is infinite without softening.
       */
      struct ShearSoftening
      {
        double two_G0  = 0;
        double gamma_r = std::numeric_limits<double>::infinity();

        /// The correction to the tangent's stress at the accumulated strain @p e (xx, yy, xy):
        /// -2 G_0 (1 - 1 / (1 + gamma / gamma_r)) e_dev, gamma = sqrt(e_dev : e_dev / 2).
        std::array<double, 3>
        correction(const std::array<double, 3> &e) const;
      };

      const ShearSoftening &
      softening(const unsigned int k) const
      {
        return softenings[k];
      }

      /// The S_c the ice stress is measured at (from 0).
      static constexpr double ice_stress_saturation = 0.01;

      const RvePool &
      rve_pool() const
      {
        return *pool;
      }

      /// Collective only in that the counts were summed when they were made.
      const PromotionStatistics &
      statistics() const
      {
        return stats;
      }

      const std::vector<physics::PointFailure> &
      new_failures() const override
      {
        return pool->new_failures();
      }

      bool
      continues_after_failure() const override
      {
        return pool->continues_after_failure();
      }

      std::string
      failure_note() const override
      {
        return pool->failure_note();
      }

      void
      start_run(dealii::TimerOutput *timer) override;

      void
      stop_timing() override
      {
        pool->stop_timing();
      }

      /// "RVEs N of M".
      std::string
      progress_note() const override;

      std::string
      record_file() const override
      {
        return "rves.csv";
      }

      /// The pool's columns and the model's points.
      std::string
      record_header() const override;

      std::string
      record_row() const override;

      /// The pool's summary and a line of the promotions and their stress jumps.
      std::string
      summary(double wall_seconds) const override;

      bool
      write_snapshot(unsigned long long id, const std::string &prefix) const override
      {
        return pool->write_snapshot(id, prefix);
      }

      /// The statistics, then the pool's state.
      /// The children of split points that had an RVE continue from copies of it.
      void
      copy_states(
          const std::vector<std::pair<unsigned long long, unsigned long long>> &pairs) override
      {
        pool->copy_states(pairs);
      }

      /// The RVEs of merged-away points go.
      void
      forget_states(const std::vector<unsigned long long> &ids) override
      {
        pool->forget_states(ids);
      }

      std::string
      serialize() const override;

      void
      deserialize(const std::string &bytes) override;

      /// The statistics (PREFIX + "statistics", as bytes), then the pool's columns.
      void
      save(ColumnWriter &out, const std::string &prefix) const override;

      void
      load(ColumnReader &in, const std::string &prefix) override;

    private:
      /// Whether a criterion fires at a point after its step (@p s: its stress, @p h: its
      /// history).
      bool
      fires(const physics::StressIncrement<2>   &point,
            const dealii::SymmetricTensor<2, 2> &s,
            const physics::PointHistory<2>      &h) const;

      /// Marks (in @p promote) the points without an RVE that a neighbour's firing promotes:
      /// within the neighbourhood distance of a point of any rank where @p fire is set.
      void
      add_neighbours(const std::vector<physics::StressIncrement<2>> &points,
                     const std::vector<physics::PointHistory<2>>    &histories,
                     const std::vector<char>                        &fire,
                     std::vector<char>                              &promote) const;

      /// Rebalances the pool when its RVEs have grown by a tenth since the last time.
      void
      rebalance_if_grown();

      std::unique_ptr<RvePool>           pool;
      physics::PromotionParameters       where;
      std::unique_ptr<Expression<2>>     region;
      std::vector<ElasticTangent>        tangents;
      std::vector<std::array<double, 3>> ice_stresses;
      std::vector<ShearSoftening>        softenings;
      double                             beta_s;
      PromotionStatistics                stats;
      double                             jump_sum        = 0;
      std::uint64_t                      rves_at_balance = 0;
      // Scratch of one call.
      std::vector<unsigned long long>            rve_ids;
      std::vector<physics::StressIncrement<2>>   rve_increments;
      std::vector<dealii::SymmetricTensor<2, 2>> rve_stresses;
      std::vector<std::size_t>                   rve_points;
      std::vector<char>                          fire, promote;
    };
  } // namespace coupling
} // namespace frost
