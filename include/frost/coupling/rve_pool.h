#pragma once

#include <frost/dem/rve.h>
#include <frost/dem/rve_health.h>
#include <frost/physics/dem_rve_parameters.h>
#include <frost/physics/effective_stress_model.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mpi.h>

namespace dealii
{
  class TimerOutput;
}
#include <stdexcept>
#include <string>
#include <vector>

namespace frost
{
  namespace coupling
  {
    /// One failed RVE: the material point's id and what happened.
    struct RveFailureReport
    {
      unsigned long long id;
      dem::Health        health;
    };

    /**
     * The 2D elastic tangent of an RVE within one increment: C maps the strain increments
     * (d eps_xx, d eps_yy, d eps_xy) to the stress increments (d sigma_xx, d sigma_yy,
     * d sigma_xy), tensor components, so that an isotropic RVE has C = [[lambda + 2 G, lambda,
     * 0], [lambda, lambda + 2 G, 0], [0, 0, 2 G]]. The continuum law of a point that has no RVE
     * yet starts from it (issue 18).
     */
    struct ElasticTangent
    {
      double C[3][3] = {};

      /// The isotropic part: lambda from the mean of C_01 and C_10.
      double
      lame_lambda() const
      {
        return 0.5 * (C[0][1] + C[1][0]);
      }

      /// The isotropic part: G = C_22 / 2.
      double
      shear_modulus() const
      {
        return 0.5 * C[2][2];
      }
    };

    /// Sums over all RVEs of a pool (the same on every rank).
    struct RveStatistics
    {
      std::uint64_t n_rves = 0, n_failed = 0;
      std::uint64_t intact_bonds = 0, formed = 0, broken_tension = 0, broken_shear = 0, melted = 0;
      double        mean_coordination    = 0;
      double        max_unbalanced_force = 0;
      std::uint64_t dem_steps = 0, grain_steps = 0;
      /// Candidate pairs in the Verlet lists, and those of them that hold a broken bond (kept,
      /// even out of range, until the ice melts).
      std::uint64_t pairs = 0, broken_pairs = 0;
      /// Bytes the RVE states hold in their arrays (capacity, not size): all, and the pair lists.
      std::uint64_t state_bytes = 0, pair_bytes = 0;
    };

    /**
     * The DEM RVE effective-stress model (paper Secs. 4-5): one frost-dem RVE per material point,
     * keyed by the point's global id, each a copy of a prepared packing when it is first needed
     * (point id k takes packing k mod n of n packings). Each MPM step hands every RVE its
     * displacement-gradient increment with the thermal part removed, grad u = dt grad v_s - beta_s
     * dT I (Eq. 51), and its ice saturation S_c. The RVE applies it over its DEM steps
     * (IncrementControl) and returns its homogenised stress (Eq. 53). An RVE keeps its history
     * (contacts, bonds, cell) from step to step.
     *
     * Distribution: the RVEs do not live with their material points. Rank r owns the ids in
     * [bounds[r], bounds[r+1]), contiguous ranges of equal cost (grains plus candidate pairs),
     * rebalanced every rebalance_interval calls. Each call sends every increment to the owner of
     * its RVE and the stress back, so an RVE survives the migration of its point, and the result
     * of an RVE does not depend on where it runs. The RVEs of a rank run on all its threads (TBB).
     */
    class RvePool final : public physics::EffectiveStressModel<2>
    {
    public:
      /// Steps between two rebalancings of the RVEs over the ranks, unless the caller says.
      static constexpr unsigned int default_rebalance_interval = 100;

      /**
       * The RVE of point id starts from @p packings[id % packings.size()] (one packing:
       * '{packing}');
       * @p beta_s is the grains' linear expansivity (Eq. 51), @p p_wave_modulus the modulus the
       * critical time step uses. If @p may_freeze, the stiffness within one increment is also
       * measured frozen (S_c = 1: the frozen contact modulus of Eq. 49, with bonds), since a
       * scene with phase change must stay stable where its soil freezes.
       */
      RvePool(const std::vector<dem::RveState> &packings,
              const dem::IncrementControl      &control,
              double                            beta_s,
              double                            p_wave_modulus,
              MPI_Comm                          comm,
              const dem::HealthLimits          &limits             = {},
              unsigned int                      rebalance_interval = default_rebalance_interval,
              bool                              may_freeze         = false);

      /// Collective. An RVE that fails returns the point's previous stress and is no longer run;
      /// new_failures() lists it on every rank. Every point's history says it has an RVE.
      void
      update_stresses(const std::vector<unsigned long long>          &ids,
                      const std::vector<physics::StressIncrement<2>> &increments,
                      std::vector<dealii::SymmetricTensor<2, 2>>     &stresses,
                      std::vector<physics::PointHistory<2>>          &histories) override;

      /// The same without histories (a pool used on its own, or inside another model).
      void
      update_stresses(const std::vector<unsigned long long>          &ids,
                      const std::vector<physics::StressIncrement<2>> &increments,
                      std::vector<dealii::SymmetricTensor<2, 2>>     &stresses);

      /// Collective: the stresses of the RVEs of @p ids (created from the packing if needed).
      void
      initial_stresses(const std::vector<unsigned long long>          &ids,
                       const std::vector<physics::StressIncrement<2>> &points,
                       std::vector<dealii::SymmetricTensor<2, 2>>     &stresses,
                       std::vector<physics::PointHistory<2>>          &histories) override;

      /// The same without histories.
      void
      initial_stresses(const std::vector<unsigned long long>      &ids,
                       std::vector<dealii::SymmetricTensor<2, 2>> &stresses);

      /**
       * Collective. Creates the RVEs of @p ids, which must not exist yet, from their packings and
       * drives each through its point's history (issue 18): the displacement gradient
       * @p histories[k] (thermal strain out) in @p n_increments[k] equal increments of this
       * control, S_c moving linearly to @p ice_saturations[k], then @p relaxation_steps DEM steps
       * at a fixed cell. Returns their stresses in @p stresses; an RVE that fails on the way is
       * reported as in update_stresses() and its point keeps what @p stresses held.
       */
      void
      promote(const std::vector<unsigned long long>      &ids,
              const std::vector<dealii::Tensor<2, 2>>    &histories,
              const std::vector<unsigned int>            &n_increments,
              const std::vector<double>                  &ice_saturations,
              unsigned int                                relaxation_steps,
              std::vector<dealii::SymmetricTensor<2, 2>> &stresses);

      /**
       * Collective. Each pair (source, child) of split points: the child's RVE becomes a copy of
       * the source's (its grains, contacts, bonds, cell and health counters; bitwise, so that
       * both then answer equal increments with equal stresses), owned where the child's id
       * belongs. A source without an RVE leaves the child without one (it is made from its
       * packing when first needed). @p pairs must be the same on every rank.
       */
      void
      copy_states(
          const std::vector<std::pair<unsigned long long, unsigned long long>> &pairs) override;

      /// Collective. The RVEs of @p ids (points merged into others) go; ids without one are
      /// ignored.
      void
      forget_states(const std::vector<unsigned long long> &ids) override;

      /// The larger of the given modulus and the one measured for one increment of this control
      /// (the RVE's stiffness within one increment).
      double
      p_wave_modulus() const override
      {
        return std::max(given_modulus, increment_modulus);
      }

      /**
       * The elastic tangent within one increment of @p strain of this control, measured on copies
       * of @p packing as measured_increment_modulus() is (each column the response to one strain
       * component minus the drift under a zero increment; @p frozen: at S_c = 1 with the grains
       * kept at their size). Its C_11 is that measurement for the same strain, exactly.
       */
      ElasticTangent
      measure_tangent(const dem::RveState &packing, double strain, bool frozen) const
      {
        return measure_tangent(packing, strain, frozen, control);
      }

      /// The same with the increment spread as @p increment says (e.g. over many DEM steps and
      /// relaxed: the tangent of slow loading).
      ElasticTangent
      measure_tangent(const dem::RveState         &packing,
                      double                       strain,
                      bool                         frozen,
                      const dem::IncrementControl &increment) const;

      /**
       * The stress the ice of Eq. 45 puts into @p packing at a fixed cell, per unit of S_c: the
       * response to S_c rising from the packing's to @p S_c, spread as @p increment says, minus
       * the drift at the packing's S_c, over the rise (xx, yy, xy).
       */
      std::array<double, 3>
      measure_ice_stress(const dem::RveState         &packing,
                         double                       S_c,
                         const dem::IncrementControl &increment) const;

      /// The packings the RVEs start from.
      const std::vector<dem::RveState> &
      starting_packings() const
      {
        return packings;
      }

      /// The increment control of every RVE step.
      const dem::IncrementControl &
      increment_control() const
      {
        return control;
      }

      /// The communicator of the pool's ranks.
      MPI_Comm
      communicator() const
      {
        return comm;
      }

      /// The thermal expansivity the increments are corrected by (Eq. 51).
      double
      thermal_expansivity() const
      {
        return beta_s;
      }

      /// Constrained modulus of one increment, measured on a copy of the packing.
      double
      measured_increment_modulus() const
      {
        return increment_modulus;
      }

      std::string
      name() const override
      {
        return "DEM RVE";
      }

      /// The locally owned RVE of point @p id (created from the packing if it does not exist).
      dem::Rve &
      rve(unsigned long long id);

      /// RVEs owned by this rank.
      std::size_t
      size() const
      {
        return rves.size();
      }

      /// The rank that owns the RVE of @p id (after the first collective call).
      unsigned int
      owner(unsigned long long id) const;

      /// Moves RVEs between ranks so that each owns a contiguous id range of equal cost
      /// (collective).
      void
      rebalance();

      /// Writes the RVE of point @p id (grains, contacts, cell: dem::write_snapshot) to the CSV
      /// files PREFIX_*.csv, on the rank that owns it (not collective); returns whether this rank
      /// wrote it.
      bool
      write_snapshot(unsigned long long id, const std::string &prefix) const override;

      /// Sums over all RVEs (collective).
      RveStatistics
      statistics() const;

      /// Wall time (s) of this rank in the DEM steps and in the exchange with the points.
      double dem_seconds = 0, exchange_seconds = 0;

      /// Times the DEM steps and the exchange also as the sections "DEM (RVE steps)" and
      /// "RVE exchange" of @p timer (inside the scene's "stress update"); nullptr: not.
      void
      set_timer(dealii::TimerOutput *timer)
      {
        this->timer = timer;
      }

      /// RVEs that failed in the last call (the same list on every rank, sorted by id).
      const std::vector<RveFailureReport> &
      failure_reports() const
      {
        return last_failures;
      }

      /// The same as the model interface gives them (subject "RVE", reason dem::describe()).
      const std::vector<physics::PointFailure> &
      new_failures() const override
      {
        return failures;
      }

      /// After a failure the run goes on, the failed RVEs' points keeping their last stress
      /// ('DEM RVE/Failure/Action = keep last stress'), or stops.
      void
      set_continue_after_failure(const bool keep_last_stress)
      {
        keep_going = keep_last_stress;
      }

      bool
      continues_after_failure() const override
      {
        return keep_going;
      }

      std::string
      failure_note() const override
      {
        return " (the failed RVEs are marked and keep their points' last stress if the run "
               "continues from it). Set 'DEM RVE/Failure/Action = keep last stress' to go on "
               "instead.";
      }

      /// Collective. Counts DEM steps and failures for summary() from here, and times the DEM
      /// steps and the exchange as sections of @p timer.
      void
      start_run(dealii::TimerOutput *timer) override;

      void
      stop_timing() override
      {
        timer = nullptr;
      }

      std::string
      record_file() const override
      {
        return "rves.csv";
      }

      /// Columns: RVEs, failed, intact bonds, bonds formed, broken in tension and in shear,
      /// melted, mean coordination number, largest unbalanced force.
      std::string
      record_header() const override;

      std::string
      record_row() const override;

      /// The RVE counts of the run and its cost split (DEM, exchange, the rest: MPM) on the
      /// slowest rank.
      std::string
      summary(double wall_seconds) const override;

      /// The limits an RVE is checked against.
      const dem::HealthLimits &
      health_limits() const
      {
        return limits;
      }

      /// The ownership ranges and the owned RVEs with their health counters, as bytes (for a
      /// checkpoint).
      std::string
      serialize() const override;

      /**
       * Replaces the pool's RVEs and ownership by those serialize() wrote on this rank (a restart
       * on the same number of ranks). Throws std::runtime_error on malformed data.
       */
      void
      deserialize(const std::string &part) override;

      /// The same state as columns: the pool's counters and ownership ranges, each RVE's id and
      /// health counters, and the RVEs' fields (dem::write_state_columns()).
      void
      save(ColumnWriter &out, const std::string &prefix) const override;

      void
      load(ColumnReader &in, const std::string &prefix) override;

    private:
      /// An RVE's id and its cost per increment.
      struct IdCost
      {
        unsigned long long id;
        double             cost;
      };
      struct Entry
      {
        std::unique_ptr<dem::Rve> rve;
        std::uint32_t             unsettled = 0;
        std::uint32_t             failed    = 0;
        dem::RveResult            last;
      };

      /// Stiffness within one increment of @p packing: d sigma_yy / d eps_yy of a uniaxial
      /// increment @p strain, at the packing's ice saturation or, if @p frozen, at S_c = 1 with
      /// the grains kept at their size (the stiffness, not the heave of Eq. 45).
      double
      measure_increment_modulus(const dem::RveState &packing, double strain, bool frozen) const;

      /// The copy of @p packing the stiffness measurements start from, and its ice saturation
      /// @p S_c: as it is, or if @p frozen at S_c = 1 with the grains kept at their size.
      static dem::RveState
      probe_state(const dem::RveState &packing, bool frozen, double &S_c);
      /// The packing the RVE of @p id starts from.
      const dem::RveState &
      packing_of(unsigned long long id) const
      {
        return packings[id % packings.size()];
      }
      /// Sets the owner ranges from all ids and their costs (collective).
      void
      assign_owners(const std::vector<IdCost> &local_costs);
      /// Collective: the owners of a first call, every RVE of equal cost, unless they are set.
      void
      assign_owners_once(const std::vector<unsigned long long> &ids);
      Entry &
      entry(unsigned long long id);

      /// Appends RVE @p id as [id, unsettled, failed, size, state]: the layout of rebalancing and
      /// of checkpoints.
      static void
      put_entry(std::string &out, unsigned long long id, const Entry &e);

      /// Reads an entry put_entry() wrote at @p pos; throws std::runtime_error if @p bytes end
      /// early. @p source names the bytes in messages.
      static std::pair<unsigned long long, Entry>
      get_entry(const std::string &bytes, std::size_t &pos, const std::string &source);
      double
      cost(const Entry &e) const;

      /// The common shape of an update and a promotion: the request of each of @p ids
      /// (make_request(k)) to its RVE's owner, run(entry, request) for each RVE there on all
      /// threads (a dem::Health; an RVE that failed before is not run and keeps its stress),
      /// failures gathered on every rank, and the stresses back in @p stresses in the order of
      /// @p ids. @p new_rves: the ids must not have RVEs yet, and the failures add to the step's.
      template <typename MakeRequest, typename Run>
      void
      run_at_owners(const std::vector<unsigned long long>      &ids,
                    const MakeRequest                          &make_request,
                    bool                                        new_rves,
                    const Run                                  &run,
                    std::vector<dealii::SymmetricTensor<2, 2>> &stresses);

      /// Keeps the failures of the last call (sorted by id) in both forms; @p append: adds them
      /// to those of the last call (a promotion in the same step).
      void
      set_failures(std::vector<RveFailureReport> &&all, bool append = false);

      std::vector<dem::RveState>          packings;
      dem::IncrementControl               control;
      double                              beta_s, given_modulus, increment_modulus = 0;
      MPI_Comm                            comm;
      dem::HealthLimits                   limits;
      unsigned int                        rebalance_interval, calls = 0;
      std::vector<unsigned long long>     bounds;
      std::map<unsigned long long, Entry> rves;
      std::vector<RveFailureReport>       last_failures;
      std::vector<physics::PointFailure>  failures;
      /// Counts at start_run(): DEM and grain steps, and failures since.
      std::uint64_t        run_dem_steps = 0, run_grain_steps = 0, run_failures = 0;
      bool                 keep_going = false;
      dealii::TimerOutput *timer      = nullptr;
    };
  } // namespace coupling
} // namespace frost
