// The RVEs of split points (issue 19): RvePool::copy_states() gives each child a copy of its
// source's RVE, on whichever rank the child's id belongs. After the copy a child answers the
// increments of its source with bitwise its source's stresses, step after step and across a
// rebalancing, and not with those of an RVE made anew from the packing; a child whose source has
// no RVE starts from the packing, even where its id held an RVE before. After a merge the merged
// point goes on with the RVE it kept and the others' RVEs go. The points are spread
// over the ranks; the stresses, gathered, print the same hash on 1 and 2 ranks.
#include <frost/coupling/mpi_exchange.h>
#include <frost/coupling/rve_pool.h>
#include <frost/dem/state_file.h>

#include <deal.II/base/mpi.h>

#include <cstdint>
#include <dem_test_tools.h>
#include <frost_tests.h>
#include <map>
#include <sstream>
#include <vector>

using namespace frost;

namespace
{
  struct Answer
  {
    unsigned long long id;
    double             xx, yy, xy;
  };

  /// The increment of step @p k for a point driven as point @p key is (its history).
  physics::StressIncrement<2>
  increment(const unsigned long long key, const int k)
  {
    physics::StressIncrement<2> inc;
    auto                       &L = inc.velocity_gradient_increment;
    L[0][0]                       = -2e-5 * (1 + 0.3 * key) * (k % 3 == 2 ? -0.5 : 1.0);
    L[1][1]                       = 1e-5 * key - 1e-5 * k;
    L[0][1]                       = 4e-6 * (k - 2) * key;
    inc.temperature_increment     = 0.1 * k;
    return inc;
  }

  /// One step of the points @p keys (id, driven as): each rank passes its share (by index),
  /// every rank gets all stresses.
  std::map<unsigned long long, Answer>
  step(coupling::RvePool                                                    &pool,
       const std::vector<std::pair<unsigned long long, unsigned long long>> &keys,
       const int                                                             k)
  {
    const unsigned int              me = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    const unsigned int              n  = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
    std::vector<unsigned long long> ids;
    std::vector<physics::StressIncrement<2>>   increments;
    std::vector<dealii::SymmetricTensor<2, 2>> stresses;
    for (std::size_t p = 0; p < keys.size(); ++p)
      if (p % n == me)
      {
        ids.push_back(keys[p].first);
        increments.push_back(increment(keys[p].second, k));
      }
    stresses.resize(ids.size());
    pool.update_stresses(ids, increments, stresses);
    std::vector<Answer> local;
    for (std::size_t p = 0; p < ids.size(); ++p)
      local.push_back({ids[p], stresses[p][0][0], stresses[p][1][1], stresses[p][0][1]});
    std::map<unsigned long long, Answer> all;
    for (const auto &a : coupling::all_gather_concatenated(MPI_COMM_WORLD, local))
      all[a.id] = a;
    return all;
  }

  bool
  same(const Answer &a, const Answer &b)
  {
    return a.xx == b.xx && a.yy == b.yy && a.xy == b.xy;
  }

  /// FNV-1a over the stresses' bytes, in id order, continuing from @p h.
  std::uint64_t
  hash(const std::map<unsigned long long, Answer> &answers, std::uint64_t h)
  {
    for (const auto &[id, a] : answers)
      for (const double v : {a.xx, a.yy, a.xy})
        h = dem::fnv1a(reinterpret_cast<const char *>(&v), sizeof(double), h);
    return h;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const dem::RveState                      packing = dem_test::compacted_packing(40, 7);
  coupling::RvePool pool({packing}, dem::IncrementControl{3, 2}, 1.5e-5, 23.53e6, MPI_COMM_WORLD);

  // Points 1 to 6 and 13 with their own histories.
  std::vector<std::pair<unsigned long long, unsigned long long>> keys;
  for (const unsigned long long id : {1, 2, 3, 4, 5, 6, 13})
    keys.emplace_back(id, id);
  std::uint64_t h = 14695981039346656037ull; // FNV-1a offset basis
  for (int k = 0; k < 4; ++k)
    h = hash(step(pool, keys, k), h);

  // Point 2 splits into 10 and 11, point 3 into 12; 13 is a new child of point 77, which has no
  // RVE (13's old RVE belonged to a point that is gone).
  pool.copy_states({{2, 10}, {2, 11}, {3, 12}, {77, 13}});
  keys = {{1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5}, {6, 6}, {10, 2}, {11, 2}, {12, 3}, {13, 20}};
  // Point 20 appears now: an RVE made anew from the packing, driven as 13 is.
  keys.emplace_back(20, 20);
  bool copies = true, fresh = true, not_fresh = true;
  for (int k = 4; k < 10; ++k)
  {
    if (k == 7)
      pool.rebalance();
    const auto a = step(pool, keys, k);
    h            = hash(a, h);
    copies &= same(a.at(10), a.at(2)) && same(a.at(11), a.at(2)) && same(a.at(12), a.at(3));
    fresh &= same(a.at(13), a.at(20));
    not_fresh &= !same(a.at(10), a.at(20)) && !same(a.at(2), a.at(3));
  }
  // Points 4 and 5 merge into 4, which goes on with 5's RVE (copied, point 30 gets another
  // copy), and 5's RVE goes, as does 6's (merged away too): two RVEs fewer, one more.
  const auto n_before = pool.statistics().n_rves;
  pool.copy_states({{5, 4}, {5, 30}});
  pool.forget_states({5, 6});
  const auto n_after = pool.statistics().n_rves;
  keys               = {{4, 5}, {30, 5}};
  bool merged        = true;
  for (int k = 10; k < 13; ++k)
  {
    const auto a = step(pool, keys, k);
    h            = hash(a, h);
    merged &= same(a.at(4), a.at(30));
  }

  // Every rank computed the same flags from the same gathered stresses; rank 0 reports.
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    return 0;
  frost_tests::check(copies,
                     "the children of points 2 and 3 answer their parents' increments with "
                     "bitwise their parents' stresses, before and after a rebalancing");
  frost_tests::check(not_fresh,
                     "a copied RVE answers otherwise than one made anew from the packing, and "
                     "points 2 and 3 differ");
  frost_tests::check(fresh,
                     "a child whose source has no RVE starts from the packing, not from the RVE "
                     "its id held before");

  frost_tests::check(merged && n_after + 1 == n_before,
                     "after a merge the merged point goes on with the RVE it kept, and the "
                     "RVEs of the points merged away are gone (" +
                         std::to_string(n_before) + " RVEs before, " + std::to_string(n_after) +
                         " after)");

  std::ostringstream hex;
  hex << std::hex << h;
  std::cout << "stresses hash " << hex.str() << std::endl;
  return frost_tests::finish();
}
