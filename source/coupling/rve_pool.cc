#include <frost/coupling/mpi_exchange.h>
#include <frost/coupling/rve_pool.h>
#include <frost/dem/fabric.h>
#include <frost/dem/prefetch.h>
#include <frost/dem/state_arrays.h>
#include <frost/dem/state_columns.h>
#include <frost/dem/state_file.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <chrono>
#include <climits>
#include <cstdio>
#include <numeric>
#include <optional>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace frost
{
  namespace coupling
  {
    namespace
    {
      using Clock = std::chrono::steady_clock;

      double
      seconds_since(const Clock::time_point &start)
      {
        return std::chrono::duration<double>(Clock::now() - start).count();
      }

      /// What a point sends the owner of its RVE: id, grad u (4), Delta T, S_c, current stress (3).
      struct Request
      {
        unsigned long long id;
        double             grad_v[4];
        double             dT, S_c;
        double             stress[3];
      };

      /// What the owner sends back.
      struct Reply
      {
        double        stress[3];
        std::uint32_t health;
        std::uint32_t pad = 0;
      };

      constexpr std::uint64_t pool_magic = 0x4c4f4f5045565246ull; // "FRVEPOOL"
    }                                                             // namespace


    RvePool::RvePool(const std::vector<dem::RveState> &packings,
                     const dem::IncrementControl      &control,
                     const double                      beta_s,
                     const double                      p_wave_modulus,
                     MPI_Comm                          comm,
                     const dem::HealthLimits          &limits,
                     const unsigned int                rebalance_interval,
                     const bool                        may_freeze)
        : packings(packings)
        , control(control)
        , beta_s(beta_s)
        , given_modulus(p_wave_modulus)
        , comm(comm)
        , limits(limits)
        , rebalance_interval(rebalance_interval)
    {
      AssertThrow(control.steps > 0, dealii::ExcMessage("An RVE needs at least one DEM step."));
      AssertThrow(!packings.empty(), dealii::ExcMessage("The RVE pool needs a packing."));
      for (const auto &p : packings)
      {
        increment_modulus = std::max(increment_modulus, measure_increment_modulus(p, 1e-6, false));
        if (may_freeze)
          increment_modulus = std::max(increment_modulus, measure_increment_modulus(p, 1e-6, true));
      }
    }


    dem::RveState
    RvePool::probe_state(const dem::RveState &packing, const bool frozen, double &S_c)
    {
      dem::RveState state = packing;
      S_c                 = packing.ice_saturation;
      if (frozen)
      {
        state.parameters.ice_volume_factor = 0;
        S_c                                = 1;
      }
      return state;
    }


    double
    RvePool::measure_increment_modulus(const dem::RveState &packing,
                                       const double         strain,
                                       const bool           frozen) const
    {
      // The stiffness an RVE shows within one increment of this control: the response to a
      // uniaxial compression increment minus its drift under a zero increment (a prepared packing
      // is in equilibrium only to a tolerance, and a frozen one forms its bonds in it).
      double        S_c   = 0;
      dem::RveState state = probe_state(packing, frozen, S_c);
      dem::Rve      loaded(state), idle(state);
      const auto    a = loaded.apply(dem::Mat2{0, 0, 0, -strain}, S_c, control);
      const auto    b = idle.apply(dem::Mat2{}, S_c, control);
      return std::abs(a.stress.yy - b.stress.yy) / strain;
    }


    ElasticTangent
    RvePool::measure_tangent(const dem::RveState         &packing,
                             const double                 strain,
                             const bool                   frozen,
                             const dem::IncrementControl &increment) const
    {
      double              S_c   = 0;
      const dem::RveState state = probe_state(packing, frozen, S_c);
      const auto          C     = dem::secant_stiffness(state, S_c, strain, increment);
      ElasticTangent      tangent;
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int c = 0; c < 3; ++c)
          tangent.C[k][c] = C[k][c];
      return tangent;
    }


    std::array<double, 3>
    RvePool::measure_ice_stress(const dem::RveState         &packing,
                                const double                 S_c,
                                const dem::IncrementControl &increment) const
    {
      dem::Rve             idle(packing), frozen(packing);
      const double         S_0 = packing.ice_saturation;
      const dem::RveResult a   = frozen.apply(dem::Mat2{}, S_c, increment);
      const dem::RveResult b   = idle.apply(dem::Mat2{}, S_0, increment);
      const double         dS  = S_c - S_0;
      return {{(a.stress.xx - b.stress.xx) / dS,
               (a.stress.yy - b.stress.yy) / dS,
               0.5 * (a.stress.xy + a.stress.yx - b.stress.xy - b.stress.yx) / dS}};
    }


    void
    RvePool::assign_owners_once(const std::vector<unsigned long long> &ids)
    {
      if (!bounds.empty())
        return;
      std::vector<IdCost> local;
      for (const auto id : ids)
        local.push_back({id, 1.0});
      assign_owners(local);
    }


    RvePool::Entry &
    RvePool::entry(const unsigned long long id)
    {
      auto it = rves.find(id);
      if (it == rves.end())
      {
        it              = rves.emplace(id, Entry()).first;
        it->second.rve  = std::make_unique<dem::Rve>(packing_of(id));
        it->second.last = it->second.rve->result();
      }
      return it->second;
    }


    dem::Rve &
    RvePool::rve(const unsigned long long id)
    {
      return *entry(id).rve;
    }


    double
    RvePool::cost(const Entry &e) const
    {
      // Work per increment: the force loop over candidate pairs and the grain loops.
      if (e.failed)
        return 1;
      const auto &s = e.rve->state();
      return (control.steps + control.relaxation_steps) * double(s.pairs.size() + s.grains.size());
    }


    unsigned int
    RvePool::owner(const unsigned long long id) const
    {
      Assert(!bounds.empty(), dealii::ExcMessage("The pool has not assigned its RVEs yet."));
      return std::upper_bound(bounds.begin() + 1, bounds.end() - 1, id) - (bounds.begin() + 1);
    }


    void
    RvePool::assign_owners(const std::vector<IdCost> &local_costs)
    {
      const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
      auto               costs   = all_gather_concatenated(comm, local_costs);
      std::sort(costs.begin(),
                costs.end(),
                [](const IdCost &a, const IdCost &b) { return a.id < b.id; });
      costs.erase(std::unique(costs.begin(),
                              costs.end(),
                              [](const IdCost &a, const IdCost &b) { return a.id == b.id; }),
                  costs.end());
      double total = 0;
      for (const auto &c : costs)
        total += c.cost;
      // Contiguous ranges of ids, cut where the running cost passes r / n_ranks of the total.
      bounds.assign(n_ranks + 1, 0);
      bounds[n_ranks]      = ULLONG_MAX;
      double       running = 0;
      unsigned int r       = 1;
      for (std::size_t k = 0; k < costs.size() && r < n_ranks; ++k)
      {
        while (r < n_ranks && running >= total * r / n_ranks)
          bounds[r++] = costs[k].id;
        running += costs[k].cost;
      }
      for (; r < n_ranks; ++r)
        bounds[r] = costs.empty() ? 0 : costs.back().id + 1;
      for (r = 1; r <= n_ranks; ++r)
        bounds[r] = std::max(bounds[r], bounds[r - 1]);
    }


    void
    RvePool::rebalance()
    {
      const unsigned int me = dealii::Utilities::MPI::this_mpi_process(comm);
      const unsigned int n  = dealii::Utilities::MPI::n_mpi_processes(comm);
      if (n == 1)
        return;
      std::vector<IdCost> local;
      for (const auto &[id, e] : rves)
        local.push_back({id, cost(e)});
      assign_owners(local);
      std::vector<std::string> send(n);
      for (auto it = rves.begin(); it != rves.end();)
      {
        const unsigned int o = owner(it->first);
        if (o == me)
        {
          ++it;
          continue;
        }
        put_entry(send[o], it->first, it->second);
        it = rves.erase(it);
      }
      const auto received = exchange_bytes(comm, std::move(send));
      for (const auto &buffer : received)
      {
        std::size_t pos = 0;
        while (pos < buffer.size())
          rves.insert(get_entry(buffer, pos, "an RVE moved between ranks"));
      }
    }


    void
    RvePool::copy_states(
        const std::vector<std::pair<unsigned long long, unsigned long long>> &pairs)
    {
      // Before the first collective call no RVE exists yet, and every child is made from its
      // packing when it is first needed, as its parent would have been.
      if (bounds.empty() || pairs.empty())
        return;
      const unsigned int       me = dealii::Utilities::MPI::this_mpi_process(comm);
      std::vector<std::string> send(dealii::Utilities::MPI::n_mpi_processes(comm));
      for (const auto &[source, child] : pairs)
      {
        const auto it = owner(source) == me ? rves.find(source) : rves.end();
        if (it != rves.end())
          put_entry(send[owner(child)], child, it->second);
      }
      // A child id held an RVE of a point that no longer exists: it goes, so that a child
      // without a source's RVE starts from its packing.
      for (const auto &pair : pairs)
        if (owner(pair.second) == me)
          rves.erase(pair.second);
      const auto received = exchange_bytes(comm, std::move(send));
      for (const auto &buffer : received)
      {
        std::size_t pos = 0;
        while (pos < buffer.size())
        {
          auto [id, e] = get_entry(buffer, pos, "an RVE copied to a split point");
          rves.insert_or_assign(id, std::move(e));
        }
      }
    }


    void
    RvePool::forget_states(const std::vector<unsigned long long> &ids)
    {
      // Every rank holds only the RVEs it owns: nothing to exchange.
      for (const auto id : ids)
        rves.erase(id);
    }


    void
    RvePool::initial_stresses(const std::vector<unsigned long long>          &ids,
                              const std::vector<physics::StressIncrement<2>> &points,
                              std::vector<dealii::SymmetricTensor<2, 2>>     &stresses,
                              std::vector<physics::PointHistory<2>>          &histories)
    {
      (void)points;
      initial_stresses(ids, stresses);
      for (auto &h : histories)
        h.rve = 1;
    }


    void
    RvePool::initial_stresses(const std::vector<unsigned long long>      &ids,
                              std::vector<dealii::SymmetricTensor<2, 2>> &stresses)
    {
      // A call with the current stresses and no increment: the RVEs are created at their owners
      // and report their packing's stress.
      std::vector<physics::StressIncrement<2>> none(ids.size());
      for (std::size_t k = 0; k < ids.size(); ++k)
        none[k].ice_saturation = packing_of(ids[k]).ice_saturation;
      assign_owners_once(ids);
      const unsigned int       me = dealii::Utilities::MPI::this_mpi_process(comm);
      const unsigned int       n  = dealii::Utilities::MPI::n_mpi_processes(comm);
      std::vector<std::string> send(n);
      for (const auto id : ids)
        put(send[owner(id)], id);
      const auto               received = exchange_bytes(comm, std::move(send));
      std::vector<std::string> reply(n);
      for (unsigned int src = 0; src < n; ++src)
      {
        std::size_t pos = 0;
        while (pos < received[src].size())
        {
          const auto      id = get<unsigned long long>(received[src], pos);
          const dem::Mat2 s  = rve(id).stress();
          for (const double v : {s.xx, s.yy, 0.5 * (s.xy + s.yx)})
            put(reply[src], v);
        }
      }
      (void)me;
      const auto answers = exchange_bytes(comm, std::move(reply));
      stresses.resize(ids.size());
      std::vector<std::size_t> pos(n, 0);
      for (std::size_t k = 0; k < ids.size(); ++k)
      {
        const unsigned int o = owner(ids[k]);
        stresses[k][0][0]    = get<double>(answers[o], pos[o]);
        stresses[k][1][1]    = get<double>(answers[o], pos[o]);
        stresses[k][0][1]    = get<double>(answers[o], pos[o]);
      }
    }


    void
    RvePool::update_stresses(const std::vector<unsigned long long>          &ids,
                             const std::vector<physics::StressIncrement<2>> &increments,
                             std::vector<dealii::SymmetricTensor<2, 2>>     &stresses,
                             std::vector<physics::PointHistory<2>>          &histories)
    {
      update_stresses(ids, increments, stresses);
      for (auto &h : histories)
        h.rve = 1;
    }


    template <typename MakeRequest, typename Run>
    void
    RvePool::run_at_owners(const std::vector<unsigned long long>      &ids,
                           const MakeRequest                          &make_request,
                           const bool                                  new_rves,
                           const Run                                  &run,
                           std::vector<dealii::SymmetricTensor<2, 2>> &stresses)
    {
      const unsigned int                        n = dealii::Utilities::MPI::n_mpi_processes(comm);
      std::optional<dealii::TimerOutput::Scope> section;
      if (timer)
        section.emplace(*timer, "RVE exchange");
      auto                     start = Clock::now();
      std::vector<std::string> send(n);
      for (std::size_t k = 0; k < ids.size(); ++k)
        put(send[owner(ids[k])], make_request(k));
      const auto requests = exchange_bytes(comm, std::move(send));

      // The owned RVEs of this call, run on all threads. The map changes (new RVEs) only here,
      // before the parallel part.
      struct Job
      {
        Entry       *e;
        Request      q;
        unsigned int src;
        Reply        reply;
      };
      std::vector<Job> jobs;
      for (unsigned int src = 0; src < n; ++src)
      {
        std::size_t pos = 0;
        while (pos < requests[src].size())
        {
          const auto q = get<Request>(requests[src], pos);
          AssertThrow(!new_rves || rves.find(q.id) == rves.end(),
                      dealii::ExcMessage("Point " + std::to_string(q.id) +
                                         " is promoted to an RVE it has already."));
          jobs.push_back({&entry(q.id), q, src, Reply{}});
        }
      }
      exchange_seconds += seconds_since(start);

      section.reset();
      if (timer)
        section.emplace(*timer, "DEM (RVE steps)");
      start = Clock::now();
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, jobs.size()),
                        [&](const tbb::blocked_range<std::size_t> &range)
                        {
                          // Nothing queued for prefetching outlives this range, whatever the
                          // steps threw.
                          struct ClearQueue
                          {
                            ~ClearQueue() { dem::thread_prefetch_queue().clear(); }
                          } clear_queue;
                          for (std::size_t k = range.begin(); k < range.end(); ++k)
                          {
                            Job   &job = jobs[k];
                            Entry &e   = *job.e;
                            Reply &out = job.reply;
                            if (e.failed)
                            {
                              // 'keep last stress': the point keeps what it has, the RVE is not
                              // run.
                              std::copy(job.q.stress, job.q.stress + 3, out.stress);
                              continue;
                            }
                            // The next RVE of this range is fetched into the caches while
                            // this one steps (dem/prefetch.h); no value changes.
                            if (k + 1 < range.end() && !jobs[k + 1].e->failed)
                              dem::prefetch_during_next_step(jobs[k + 1].e->rve->state());
                            dem::Health health = dem::Health::ok;
                            try
                            {
                              health = run(e, job.q);
                            }
                            catch (const std::exception &)
                            {
                              // The neighbour search refuses a cell narrower than the contact
                              // range (and a bonded pair whose grains drifted more than 32767
                              // cell periods apart, which no 16-bit image can hold).
                              health = dem::Health::cell_collapses;
                            }
                            if (health != dem::Health::ok)
                            {
                              e.failed = 1;
                              std::copy(job.q.stress, job.q.stress + 3, out.stress);
                            }
                            else
                            {
                              out.stress[0] = e.last.stress.xx;
                              out.stress[1] = e.last.stress.yy;
                              out.stress[2] = e.last.stress.xy; // symmetric part (RveResult)
                            }
                            out.health = static_cast<std::uint32_t>(health);
                          }
                        });
      dem_seconds += seconds_since(start);
      section.reset();
      if (timer)
        section.emplace(*timer, "RVE exchange");

      // Failures are known on every rank. A failed RVE hands back the point's stress from before
      // the step, so that the step completes consistently; the scene then stops or goes on. A
      // promotion's failures add to those of the step's update.
      start = Clock::now();
      std::vector<RveFailureReport> local_failures;
      for (const Job &job : jobs)
        if (job.reply.health != 0)
          local_failures.push_back({job.q.id, static_cast<dem::Health>(job.reply.health)});
      set_failures(all_gather_concatenated(comm, local_failures), new_rves);

      // Back to the points, in the order they were sent.
      std::vector<std::string> reply(n);
      for (const Job &job : jobs)
        put(reply[job.src], job.reply);
      const auto               replies = exchange_bytes(comm, std::move(reply));
      std::vector<std::size_t> pos(n, 0);
      for (std::size_t k = 0; k < ids.size(); ++k)
      {
        const unsigned int o = owner(ids[k]);
        const auto         r = get<Reply>(replies[o], pos[o]);
        stresses[k][0][0]    = r.stress[0];
        stresses[k][1][1]    = r.stress[1];
        stresses[k][0][1]    = r.stress[2];
      }
      exchange_seconds += seconds_since(start);
    }


    void
    RvePool::update_stresses(const std::vector<unsigned long long>          &ids,
                             const std::vector<physics::StressIncrement<2>> &increments,
                             std::vector<dealii::SymmetricTensor<2, 2>>     &stresses)
    {
      AssertDimension(ids.size(), increments.size());
      AssertDimension(ids.size(), stresses.size());
      assign_owners_once(ids);
      if (rebalance_interval > 0 && calls > 0 && calls % rebalance_interval == 0)
      {
        const auto start = Clock::now();
        rebalance();
        exchange_seconds += seconds_since(start);
      }
      ++calls;
      run_at_owners(
          ids,
          [&](const std::size_t k)
          {
            const auto &inc = increments[k];
            const auto &L   = inc.velocity_gradient_increment;
            return Request{ids[k],
                           {L[0][0], L[0][1], L[1][0], L[1][1]},
                           inc.temperature_increment,
                           inc.ice_saturation,
                           {stresses[k][0][0], stresses[k][1][1], stresses[k][0][1]}};
          },
          false,
          [&](Entry &e, const Request &q)
          {
            const double   *g   = q.grad_v;
            const double    e_T = beta_s * q.dT;
            const dem::Mat2 grad_u{g[0] - e_T, g[1], g[2], g[3] - e_T};
            e.last = e.rve->apply(grad_u, q.S_c, control);
            return dem::check_health(*e.rve, e.last, limits, e.unsettled);
          },
          stresses);
    }


    void
    RvePool::promote(const std::vector<unsigned long long>      &ids,
                     const std::vector<dealii::Tensor<2, 2>>    &histories,
                     const std::vector<unsigned int>            &n_increments,
                     const std::vector<double>                  &ice_saturations,
                     const unsigned int                          relaxation_steps,
                     std::vector<dealii::SymmetricTensor<2, 2>> &stresses)
    {
      AssertDimension(ids.size(), histories.size());
      AssertDimension(ids.size(), n_increments.size());
      AssertDimension(ids.size(), ice_saturations.size());
      AssertDimension(ids.size(), stresses.size());
      assign_owners_once(ids);
      // A promotion travels as an update's request: the history in place of grad u, the number
      // of increments in place of Delta T.
      run_at_owners(
          ids,
          [&](const std::size_t k)
          {
            const auto &H = histories[k];
            return Request{ids[k],
                           {H[0][0], H[0][1], H[1][0], H[1][1]},
                           static_cast<double>(n_increments[k]),
                           ice_saturations[k],
                           {stresses[k][0][0], stresses[k][1][1], stresses[k][0][1]}};
          },
          true,
          [&](Entry &e, const Request &q)
          {
            const double      *H = q.grad_v;
            const unsigned int m = static_cast<unsigned int>(q.dT);
            const double       w = m > 0 ? 1.0 / m : 0.0;
            const dem::Mat2    grad_u{H[0] * w, H[1] * w, H[2] * w, H[3] * w};
            const double       S_0    = e.rve->state().ice_saturation;
            dem::Health        health = dem::Health::ok;
            // The history in m equal increments (S_c along), each checked as a step's, then
            // relaxed.
            for (unsigned int i = 1; i <= m && health == dem::Health::ok; ++i)
            {
              e.last = e.rve->apply(grad_u, S_0 + (q.S_c - S_0) * i / m, control);
              health = dem::check_health(*e.rve, e.last, limits, e.unsettled);
            }
            if (health == dem::Health::ok && relaxation_steps > 0)
            {
              e.last = e.rve->apply(dem::Mat2{}, q.S_c, {relaxation_steps, 0});
              health = dem::check_health(*e.rve, e.last, limits, e.unsettled);
            }
            return health;
          },
          stresses);
    }


    bool
    RvePool::write_snapshot(const unsigned long long id, const std::string &prefix) const
    {
      const auto it = rves.find(id);
      if (it == rves.end())
        return false;
      dem::write_snapshot(it->second.rve->state(), it->second.rve->contact_law(), prefix);
      return true;
    }


    void
    RvePool::set_failures(std::vector<RveFailureReport> &&all, const bool append)
    {
      run_failures += all.size();
      if (append)
        last_failures.insert(last_failures.end(), all.begin(), all.end());
      else
        last_failures = std::move(all);
      std::sort(last_failures.begin(),
                last_failures.end(),
                [](const auto &a, const auto &b) { return a.id < b.id; });
      failures.clear();
      for (const auto &f : last_failures)
        failures.push_back({f.id, "RVE", dem::describe(f.health, limits)});
    }


    void
    RvePool::start_run(dealii::TimerOutput *timer)
    {
      this->timer     = timer;
      const auto st   = statistics();
      run_dem_steps   = st.dem_steps;
      run_grain_steps = st.grain_steps;
      run_failures    = 0;
    }


    std::string
    RvePool::record_header() const
    {
      return "rves,failed,intact_bonds,bonds_formed,broken_tension,broken_shear,melted,"
             "mean_coordination,max_unbalanced_force\n";
    }


    std::string
    RvePool::record_row() const
    {
      const auto st = statistics();
      char       row[400];
      std::snprintf(row,
                    sizeof(row),
                    "%llu,%llu,%llu,%llu,%llu,%llu,%llu,%.6g,%.6g\n",
                    (unsigned long long)st.n_rves,
                    (unsigned long long)st.n_failed,
                    (unsigned long long)st.intact_bonds,
                    (unsigned long long)st.formed,
                    (unsigned long long)st.broken_tension,
                    (unsigned long long)st.broken_shear,
                    (unsigned long long)st.melted,
                    st.mean_coordination,
                    st.max_unbalanced_force);
      return row;
    }


    std::string
    RvePool::summary(const double wall) const
    {
      // Cost split of the slowest rank: DEM (the RVE steps), exchange (increments to the RVEs'
      // owners and stresses back), MPM (all the rest of the run).
      const auto   st       = statistics();
      const double dem_s    = dealii::Utilities::MPI::max(dem_seconds, comm);
      const double exchange = dealii::Utilities::MPI::max(exchange_seconds, comm);
      char         line[400];
      std::string  out;
      std::snprintf(line,
                    sizeof(line),
                    "RVEs: %llu (%llu failed), %llu DEM steps in this run; intact bonds %llu, "
                    "formed %llu, broken %llu (tension) + %llu (shear), melted %llu\n",
                    (unsigned long long)st.n_rves,
                    (unsigned long long)run_failures,
                    (unsigned long long)(st.dem_steps - run_dem_steps),
                    (unsigned long long)st.intact_bonds,
                    (unsigned long long)st.formed,
                    (unsigned long long)st.broken_tension,
                    (unsigned long long)st.broken_shear,
                    (unsigned long long)st.melted);
      out += line;
      std::snprintf(line,
                    sizeof(line),
                    "Cost (wall s, slowest rank): MPM %.3f, DEM %.3f, exchange %.3f; %.4e RVE "
                    "steps per second, %.4e grain steps per second of DEM time\n",
                    wall - dem_s - exchange,
                    dem_s,
                    exchange,
                    dem_s > 0 ? (st.dem_steps - run_dem_steps) / dem_s : 0.0,
                    dem_s > 0 ? (st.grain_steps - run_grain_steps) / dem_s : 0.0);
      out += line;
      std::snprintf(line,
                    sizeof(line),
                    "RVE states: %.1f MB, of which the Verlet lists %.1f MB (%llu pairs, %llu of "
                    "them broken bonds held until the ice melts)\n",
                    st.state_bytes / 1e6,
                    st.pair_bytes / 1e6,
                    (unsigned long long)st.pairs,
                    (unsigned long long)st.broken_pairs);
      out += line;
      return out;
    }


    RveStatistics
    RvePool::statistics() const
    {
      RveStatistics s;
      double        coordination = 0;
      for (const auto &[id, e] : rves)
      {
        const auto &st = e.rve->state();
        ++s.n_rves;
        s.n_failed += e.failed;
        s.intact_bonds += st.n_bonds;
        s.formed += st.bonds.formed;
        s.broken_tension += st.bonds.broken_tension;
        s.broken_shear += st.bonds.broken_shear;
        s.melted += st.bonds.melted;
        coordination += 2.0 * st.n_contacts / st.grains.size();
        s.max_unbalanced_force = std::max(s.max_unbalanced_force, e.last.unbalanced_force);
        const auto n0          = packing_of(id).n_steps;
        s.dem_steps += st.n_steps - n0;
        s.grain_steps += (st.n_steps - n0) * st.grains.size();
        s.pairs += st.pairs.size();
        for (const dem::Pair &q : st.pairs)
          s.broken_pairs += (q.flags & dem::pair_broken) ? 1 : 0;
        const std::uint64_t pair_bytes  = st.pairs.capacity() * sizeof(dem::Pair);
        std::uint64_t       grain_bytes = 0;
        for (const std::vector<double> *v : dem::state_arrays(st))
          grain_bytes += v->capacity() * sizeof(double);
        s.pair_bytes += pair_bytes;
        s.state_bytes += pair_bytes + grain_bytes + sizeof(dem::RveState);
      }
      using dealii::Utilities::MPI::sum;
      for (std::uint64_t *v : {&s.n_rves,
                               &s.n_failed,
                               &s.intact_bonds,
                               &s.formed,
                               &s.broken_tension,
                               &s.broken_shear,
                               &s.melted,
                               &s.dem_steps,
                               &s.grain_steps,
                               &s.pairs,
                               &s.broken_pairs,
                               &s.state_bytes,
                               &s.pair_bytes})
        *v = sum(static_cast<unsigned long long>(*v), comm);
      coordination           = sum(coordination, comm);
      s.mean_coordination    = s.n_rves > 0 ? coordination / s.n_rves : 0.0;
      s.max_unbalanced_force = dealii::Utilities::MPI::max(s.max_unbalanced_force, comm);
      return s;
    }


    std::string
    RvePool::serialize() const
    {
      std::string out;
      put(out, pool_magic);
      put(out, static_cast<std::uint64_t>(bounds.size()));
      for (const auto b : bounds)
        put(out, b);
      put(out, calls);
      put(out, static_cast<std::uint64_t>(rves.size()));
      for (auto it = rves.begin(); it != rves.end(); ++it)
      {
        const std::size_t before = out.size();
        put_entry(out, it->first, it->second);
        // The first entry's size, with a quarter to spare, sizes the buffer for all of them: the
        // RVEs of a paper case (1 GB) then do not pass through the string's doubling, which held
        // up to 1.5 GB more while a checkpoint was written.
        if (it == rves.begin())
          out.reserve(out.size() + (rves.size() - 1) * (out.size() - before) * 5 / 4);
      }
      return out;
    }


    void
    RvePool::deserialize(const std::string &part)
    {
      std::size_t pos  = 0;
      auto        need = [&](const std::size_t k)
      {
        if (pos + k > part.size())
          throw std::runtime_error("the RVE data is truncated");
      };
      need(16);
      if (get<std::uint64_t>(part, pos) != pool_magic)
        throw std::runtime_error("the RVE data has a wrong signature");
      const auto n_bounds = get<std::uint64_t>(part, pos);
      if (n_bounds != dealii::Utilities::MPI::n_mpi_processes(comm) + 1)
        throw std::runtime_error("the RVE data was written by another number of ranks");
      need(n_bounds * 8 + 12);
      bounds.resize(n_bounds);
      for (auto &b : bounds)
        b = get<unsigned long long>(part, pos);
      calls            = get<unsigned int>(part, pos);
      const auto count = get<std::uint64_t>(part, pos);
      rves.clear();
      for (std::uint64_t k = 0; k < count; ++k)
        rves.insert(get_entry(part, pos, "checkpoint"));
      if (pos != part.size())
        throw std::runtime_error("the RVE data has trailing bytes");
    }


    void
    RvePool::save(ColumnWriter &out, const std::string &prefix) const
    {
      // One row per rank: the calls so far, whether the RVEs have owners yet, and the ownership
      // ranges.
      std::vector<std::uint64_t> pool{calls, bounds.empty() ? 0u : 1u};
      pool.insert(pool.end(), bounds.begin(), bounds.end());
      pool.resize(dealii::Utilities::MPI::n_mpi_processes(comm) + 3, 0);
      out.write(prefix + "pool", pool, pool.size());
      std::vector<std::uint64_t>         ids;
      std::vector<std::uint32_t>         health;
      std::vector<const dem::RveState *> states;
      for (const auto &[id, e] : rves)
      {
        ids.push_back(id);
        health.push_back(e.unsettled);
        health.push_back(e.failed);
        states.push_back(&e.rve->state());
      }
      out.write(prefix + "id", ids);
      out.write(prefix + "unsettled_and_failed", health, 2);
      dem::write_state_columns(out, prefix + "rves/", states);
    }


    void
    RvePool::load(ColumnReader &in, const std::string &prefix)
    {
      const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
      if (in.rows(prefix + "pool") != 1)
        throw std::runtime_error("the RVE pool's state is malformed");
      const auto pool = in.read<std::uint64_t>(prefix + "pool", n_ranks + 3);
      calls           = static_cast<unsigned int>(pool[0]);
      if (pool[1] != 0)
        bounds.assign(pool.begin() + 2, pool.end());
      else
        bounds.clear();
      const auto ids    = in.read<std::uint64_t>(prefix + "id");
      const auto health = in.read<std::uint32_t>(prefix + "unsettled_and_failed", 2);
      auto       states = dem::read_state_columns(in, prefix + "rves/", "checkpoint");
      if (health.size() != 2 * ids.size() || states.size() != ids.size())
        throw std::runtime_error("the RVE pool's state is malformed");
      rves.clear();
      for (std::size_t k = 0; k < ids.size(); ++k)
      {
        Entry e;
        e.unsettled = health[2 * k];
        e.failed    = health[2 * k + 1];
        e.rve       = std::make_unique<dem::Rve>(std::move(states[k]));
        e.last      = e.rve->result();
        if (!rves.emplace(ids[k], std::move(e)).second)
          throw std::runtime_error("the RVE pool's state lists an RVE twice");
      }
    }


    void
    RvePool::put_entry(std::string &out, const unsigned long long id, const Entry &e)
    {
      const std::string bytes = dem::serialize_state(e.rve->state());
      put(out, id);
      put(out, e.unsettled);
      put(out, e.failed);
      put(out, static_cast<std::uint64_t>(bytes.size()));
      out += bytes;
    }


    std::pair<unsigned long long, RvePool::Entry>
    RvePool::get_entry(const std::string &bytes, std::size_t &pos, const std::string &source)
    {
      if (pos + 24 > bytes.size())
        throw std::runtime_error("the RVE data is truncated");
      const auto id = get<unsigned long long>(bytes, pos);
      Entry      e;
      e.unsettled     = get<std::uint32_t>(bytes, pos);
      e.failed        = get<std::uint32_t>(bytes, pos);
      const auto size = get<std::uint64_t>(bytes, pos);
      if (pos + size > bytes.size())
        throw std::runtime_error("the RVE data is truncated");
      e.rve  = std::make_unique<dem::Rve>(dem::deserialize_state(bytes.substr(pos, size), source));
      e.last = e.rve->result();
      pos += size;
      return {id, std::move(e)};
    }
  } // namespace coupling
} // namespace frost
