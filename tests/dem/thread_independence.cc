// Results do not depend on the thread count: eight RVEs driven on one thread and on four threads
// (each RVE on some thread, in another order) end in bitwise the same states.
#include <frost/dem/packing.h>
#include <frost/dem/rve.h>
#include <frost/dem/state_file.h>

#include <frost_tests.h>
#include <thread>

#include "dem_test_tools.h"

using namespace frost::dem;

namespace
{
  void
  drive(Rve &rve, const unsigned int k)
  {
    for (int call = 0; call < 10; ++call)
      rve.apply(Mat2{-1e-5 * (1 + k % 3), 2e-5, 0, 1e-5}, 0.1 * (k % 2) * call, {20, 5});
  }
} // namespace

int
main()
{
  const RveState prepared = dem_test::bonded_packing(40, 1, 5e6);

  const unsigned int n = 8;
  std::vector<Rve>   serial(n, Rve(prepared)), threaded(n, Rve(prepared));
  for (unsigned int k = 0; k < n; ++k)
    drive(serial[k], k);

  std::vector<std::thread> pool;
  for (unsigned int t = 0; t < 4; ++t)
    pool.emplace_back(
        [&, t]()
        {
          for (int k = n - 1 - t; k >= 0; k -= 4)
            drive(threaded[k], k);
        });
  for (auto &th : pool)
    th.join();

  bool same = true;
  for (unsigned int k = 0; k < n; ++k)
    same = same && serialize_state(serial[k].state()) == serialize_state(threaded[k].state());
  frost_tests::check(same, "8 RVEs: 1 thread and 4 threads give bitwise the same states");
  frost_tests::check(serial[1].result().bonds.formed > 0, "the frozen RVEs formed bonds");
  return frost_tests::finish();
}
