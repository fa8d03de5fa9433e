// frost-dem throughput benchmark: prints figures, asserts nothing.
//
//   build/dem_throughput [n_grains=420] [steps=20000] [n_rves=8] [coupled_rves=0]
//
// 1. One prepared RVE under a small constant strain rate on one thread: grain-steps per second
//    (grains x DEM steps / wall second).
// 2. n_rves independent RVEs on 1 and on all hardware threads: scaling.
// 3. The same RVE with one DEM step per call, and the fixed cost of one RVE call (apply with one
// DEM step) on a tiny RVE.
// 4. With coupled_rves > 0, the coupling's pattern (issue 18, item 6): the packing frozen and
//    bonded (Table 3's medium bonds, S_c = 0.5) and unfrozen (the same law at S_c = 0), then 8
//    coupled_rves copies of each, each taking one DEM step per call in turn as the RVE pool steps
//    them once per MPM step, on 1 and on all hardware threads, against one RVE of the same
//    packing kept in the caches with 10 steps per call. Thousands of copies do not fit in the
//    caches: the difference is the cost of the coupling's pattern (memory traffic, one call per
//    step). Each is run without and with the next copy's state prefetched during the current
//    copy's pair loop (dem/prefetch.h), as the RVE pool does.
#include <frost/dem/packing.h>
#include <frost/dem/prefetch.h>
#include <frost/dem/rve.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

using namespace frost::dem;
using Clock = std::chrono::steady_clock;

namespace
{
  double
  seconds_since(const Clock::time_point t0)
  {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }

  void
  drive(Rve &rve, const unsigned long steps)
  {
    // Oedometric compression at 1e-8 per DEM step, in calls of 10 steps (as an MPM coupling with
    // 10 DEM steps per MPM step would do).
    for (unsigned long k = 0; k < steps / 10; ++k)
      rve.apply(Mat2{0, 0, 0, -1e-7}, 0.0, {10, 0});
  }
} // namespace

int
main(int argc, char **argv)
{
  const unsigned int  n_grains = argc > 1 ? std::atoi(argv[1]) : 420;
  const unsigned long steps    = argc > 2 ? std::atol(argv[2]) : 20000;
  const unsigned int  n_rves   = argc > 3 ? std::atoi(argv[3]) : 8;

  PackingParameters pk;
  pk.n_grains = n_grains;
  ContactParameters cp;
  cp.thickness                   = 0.1;
  auto                t0         = Clock::now();
  RveState            prepared   = generate_random_packing(pk, cp);
  const unsigned long prep_steps = compact_isotropically(prepared, pk, nullptr);
  std::printf("packing: %u grains compacted to 100 kPa in %lu steps, %.2f s\n",
              n_grains,
              prep_steps,
              seconds_since(t0));

  {
    Rve rve(prepared);
    t0 = Clock::now();
    drive(rve, steps);
    const double s = seconds_since(t0);
    const auto   r = rve.result();
    std::printf("1 RVE, 1 thread: %lu steps in %.3f s: %.3e grain-steps/s (%u contacts, "
                "%.2f us per step)\n",
                steps,
                s,
                n_grains * double(steps) / s,
                r.n_contacts,
                1e6 * s / steps);
  }

  {
    // One DEM step per call, as the paper couples (doc/paper_notes.md): the call overhead shows
    // here.
    Rve rve(prepared);
    t0 = Clock::now();
    for (unsigned long k = 0; k < steps; ++k)
      rve.apply(Mat2{0, 0, 0, -1e-8}, 0.0, {1, 0});
    const double s = seconds_since(t0);
    std::printf("1 RVE, 1 thread, one DEM step per call: %.3e grain-steps/s (%.2f us per call)\n",
                n_grains * double(steps) / s,
                1e6 * s / steps);
  }

  const unsigned int hw         = std::max(1u, std::thread::hardware_concurrency());
  double             one_thread = 0;
  for (const unsigned int n_threads : {1u, hw})
  {
    std::vector<Rve> rves(n_rves, Rve(prepared));
    t0 = Clock::now();
    std::vector<std::thread> pool;
    for (unsigned int t = 0; t < n_threads; ++t)
      pool.emplace_back(
          [&, t]()
          {
            for (unsigned int k = t; k < n_rves; k += n_threads)
              drive(rves[k], steps / 4);
          });
    for (auto &th : pool)
      th.join();
    const double s    = seconds_since(t0);
    const double rate = n_rves * n_grains * double(steps / 4) / s;
    if (n_threads == 1)
      one_thread = rate;
    std::printf("%u RVEs, %u thread(s): %.3e grain-steps/s (%.2fx one thread)\n",
                n_rves,
                n_threads,
                rate,
                rate / one_thread);
  }

  {
    PackingParameters tiny = pk;
    tiny.n_grains          = 16;
    RveState small         = generate_random_packing(tiny, cp);
    compact_isotropically(small, tiny, nullptr);
    Rve                 rve(small);
    const unsigned long calls = 200000;
    t0                        = Clock::now();
    for (unsigned long k = 0; k < calls; ++k)
      rve.apply(Mat2{0, 0, 0, -1e-9}, 0.0, {1, 0});
    const double s = seconds_since(t0);
    std::printf("16-grain RVE, one DEM step per call: %.3f us per call\n", 1e6 * s / calls);
  }
  const unsigned int coupled_rves = argc > 4 ? std::atoi(argv[4]) : 0;
  if (coupled_rves > 0)
  {
    ContactParameters frozen = cp;
    frozen.bond_law.E_c0     = 6e8;
    frozen.bond_law.dE_c_max = 3e9;
    frozen.bond_law.m        = 2;
    frozen.bond_law.C_n0 = frozen.bond_law.C_t0 = 2e5;
    frozen.bond_law.dC_n_max = frozen.bond_law.dC_t_max = 50e6;
    Rve source(prepared);
    source.set_parameters(frozen);
    // Freeze in 100 increments to S_c = 0.5 (bonds form), then relax.
    for (unsigned int k = 1; k <= 100; ++k)
      source.apply(Mat2{0, 0, 0, 0}, 0.005 * k, {10, 0});
    source.apply(Mat2{0, 0, 0, 0}, 0.5, {1, 1000});
    const RveState frozen_state = source.state();
    std::printf("frozen packing: S_c = 0.5, %u bonds, %u contacts, dt = %.3e s\n",
                source.result().n_bonds,
                source.result().n_contacts,
                frozen_state.time_step);
    Rve unfrozen_rve(prepared);
    unfrozen_rve.set_parameters(frozen);
    const RveState unfrozen_state = unfrozen_rve.state();
    for (const bool is_frozen : {false, true})
    {
      // The standalone rate of this packing: one RVE, in the caches, 10 steps per call.
      {
        Rve          rve(is_frozen ? frozen_state : unfrozen_state);
        const double S_c = is_frozen ? 0.5 : 0.0;
        t0               = Clock::now();
        for (unsigned long k = 0; k < steps / 10; ++k)
          rve.apply(Mat2{0, 0, 0, -1e-7}, S_c, {10, 0});
        std::printf("standalone: 1 %s RVE, 1 thread, 10 DEM steps per call: %.3e grain-steps/s\n",
                    is_frozen ? "frozen" : "unfrozen",
                    n_grains * double(steps) / seconds_since(t0));
      }
      for (const unsigned int n : {coupled_rves})
      {
        const RveState &start = is_frozen ? frozen_state : unfrozen_state;
        const double    S_c   = is_frozen ? 0.5 : 0.0;
        double          first = 0;
        for (const bool prefetch : {false, true})
          for (const unsigned int n_threads : {1u, hw})
          {
            std::vector<Rve> rves(n, Rve(start));
            // As many grain steps per configuration: n RVEs x rounds of one step each.
            const unsigned long rounds = std::max(20ul, steps * 8 / (4 * n));
            t0                         = Clock::now();
            for (unsigned long round = 0; round < rounds; ++round)
            {
              std::vector<std::thread> pool;
              for (unsigned int t = 0; t < n_threads; ++t)
                pool.emplace_back(
                    [&, t]()
                    {
                      const unsigned int end = (t + 1) * n / n_threads;
                      for (unsigned int k = t * n / n_threads; k < end; ++k)
                      {
                        if (prefetch && k + 1 < end)
                          prefetch_during_next_step(rves[k + 1].state());
                        rves[k].apply(Mat2{0, 0, 0, -1e-8}, S_c, {1, 0});
                      }
                    });
              for (auto &th : pool)
                th.join();
            }
            const double s    = seconds_since(t0);
            const double rate = n * n_grains * double(rounds) / s;
            if (n_threads == 1)
              first = rate;
            std::printf("coupling pattern: %u %s RVEs, one DEM step each per round, %s, %u "
                        "thread(s): %.3e grain-steps/s, %.3e per thread (%.2fx one thread)\n",
                        n,
                        is_frozen ? "frozen" : "unfrozen",
                        prefetch ? "next RVE prefetched" : "no prefetch",
                        n_threads,
                        rate,
                        rate / n_threads,
                        rate / first);
          }
      }
    }
  }
  return 0;
}
