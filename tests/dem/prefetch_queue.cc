// The prefetch of the next RVE (dem/prefetch.h) changes no value: RVEs stepped in turn, each call
// preceded by the prefetch of the next one's state (the RVE pool's pattern), end bitwise where
// the same RVEs stepped without it end, through freezing, bonds forming and breaking, shear and
// thawing. The queue covers every cache line of the state's arrays and pairs, each issued once;
// the pair loop that consumes it issues two lines per pair and leaves it empty, also when the
// state has more lines than the loop issues. Queuing a state that is destroyed before the step
// (its memory freed, unmapped for large arrays) is harmless: a prefetch reads nothing into the
// program.
#include <frost/dem/prefetch.h>
#include <frost/dem/rve.h>
#include <frost/dem/state_arrays.h>
#include <frost/dem/state_file.h>

#include <cstdint>
#include <frost_tests.h>
#include <memory>

#include "dem_test_tools.h"

using namespace frost::dem;

namespace
{
  /// Cache lines of the bytes [data, data + bytes), counted from the addresses.
  std::size_t
  lines_of(const void *data, const std::size_t bytes)
  {
    if (bytes == 0)
      return 0;
    const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(data);
    return (a + bytes - 1) / 64 - a / 64 + 1;
  }

  std::size_t
  lines_of(const RveState &s)
  {
    std::size_t n = lines_of(s.pairs.data(), s.pairs.size() * sizeof(Pair));
    for (const std::vector<double> *v : state_arrays(s))
      n += lines_of(v->data(), v->size() * sizeof(double));
    return n;
  }
} // namespace

int
main()
{
  const RveState prepared = dem_test::bonded_packing(41, 5, 5e5);
  // Three RVEs driven apart (different strains), stepped in turn one call each.
  std::vector<Rve> plain(3, Rve(prepared)), prefetched(3, Rve(prepared));
  for (int call = 0; call < 30; ++call)
  {
    const double S_c = call < 20 ? 0.04 * call : 0.8 - 0.1 * (call - 19);
    for (unsigned int k = 0; k < 3; ++k)
    {
      const Mat2 grad_u{-4e-4 * (k + 1), 6e-4, 1e-4 * k, 2e-4};
      plain[k].apply(grad_u, S_c, {20, 5});
      if (k < 2)
        prefetch_during_next_step(prefetched[k + 1].state());
      else
      {
        // The last one queues a copy of the first, which is gone before the step.
        auto gone = std::make_unique<RveState>(prefetched[0].state());
        prefetch_during_next_step(*gone);
      }
      prefetched[k].apply(grad_u, S_c, {20, 5});
    }
  }
  // One DEM step with a state of 2000 grains queued, more lines than its pair loop issues: it
  // issues two per pair and leaves the queue empty.
  {
    RveState large;
    large.grains.resize(2000);
    plain[0].apply(Mat2{}, 0.0, {1, 0});
    prefetch_during_next_step(large);
    prefetched[0].apply(Mat2{}, 0.0, {1, 0});
    const std::size_t n_pairs = prefetched[0].state().pairs.size();
    frost_tests::check(thread_prefetch_queue().lines_issued() == 2 * n_pairs &&
                           thread_prefetch_queue().lines_left() == 0,
                       "a DEM step's pair loop issues two lines per pair and leaves the queue "
                       "empty, whatever it held");
  }
  // And a state whose arrays were large enough to be unmapped when freed (20,000 grains, 160 kB
  // per array), queued and gone before the step.
  {
    plain[1].apply(Mat2{}, 0.0, {1, 0});
    auto gone = std::make_unique<RveState>();
    gone->grains.resize(20000);
    prefetch_during_next_step(*gone);
    gone.reset();
    prefetched[1].apply(Mat2{}, 0.0, {1, 0});
    frost_tests::check(thread_prefetch_queue().lines_issued() > 0,
                       "a queued state freed before the step is prefetched without harm");
  }
  bool same = true;
  for (unsigned int k = 0; k < 3; ++k)
    same = same && serialize_state(plain[k].state()) == serialize_state(prefetched[k].state());
  frost_tests::check(same,
                     "3 RVEs of 41 grains, 30 calls of 25 DEM steps each: bitwise the same "
                     "state with and without the prefetch of the next RVE");
  const BondCounters &b = prefetched[0].result().bonds;
  frost_tests::check(b.formed > 0 && b.broken_tension + b.broken_shear > 0 && b.melted > 0,
                     "bonds formed, broke and melted on the way");

  const RveState &s     = prefetched[1].state();
  PrefetchQueue   queue = {};
  queue.set(s);
  frost_tests::check(queue.lines_left() == lines_of(s) && lines_of(s) > 16 && s.pairs.size() > 41,
                     "the queue holds every cache line of the grains' arrays and the pairs");
  std::size_t issued = 0;
  while (queue.lines_left() > 0 && issued <= lines_of(s))
  {
    queue.issue();
    ++issued;
  }
  frost_tests::check(issued == lines_of(s), "each of them is issued once");
  queue.set(RveState{});
  frost_tests::check(queue.lines_left() == 0, "an empty state queues nothing");
  return frost_tests::finish();
}
