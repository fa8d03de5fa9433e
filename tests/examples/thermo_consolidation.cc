// examples/thermo_consolidation, cases 1-3 (caseN.prm, paper Sec. 6.1) to t = 0.1 s instead of
// 1 s, each read as it is with only its end, snapshots and output overridden: against the
// analytical solution (Eqs. 58-60) at the snapshots 0.032 s and 0.1 s, the accuracy the example's
// README and compare.py promise: pore pressure within 2% of the load scale (q_s; for case 2 the
// peak pressure of the solution), temperature within 0.5% of T_s, and the top row of points'
// displacement within 2% of Eq. 60 at their depth (case 3, whose displacement passes through
// zero: within 2% of q_s h / M). Grains are conserved. The MPM-DEM files caseN_dem.prm are
// validated (examples/validate) but not run here: a DEM RVE per point is a benchmark's length.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <string>

#include "../mpm/consolidation_tools.h"

namespace
{
  using namespace consolidation;

  void
  run_case(const int number, const double q_s, const double T_s)
  {
    const std::string name   = "case" + std::to_string(number);
    const std::string folder = std::string(FROST_SOURCE_DIR) + "/examples/thermo_consolidation/";
    std::ofstream(name + ".prm") << "include " << folder << name << ".prm\n"
                                 << "subsection Simulation control\n  set End time = 0.1\nend\n"
                                 << "subsection Output\n  set Directory = " << name << "\n"
                                 << "  set Output interval = 0\n"
                                 << "  set Snapshot times = 0.032, 0.1\n"
                                 << "  set Progress = false\n  set Timer summary = false\nend\n";
    const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " " + name + ".prm");
    frost_tests::check(r.status == 0, name + ".prm runs");

    check_case(name, name, number, q_s, T_s, r.output);
  }
} // namespace


int
main()
{
  run_case(1, 10e3, 0);
  run_case(2, 0, 50);
  run_case(3, 10e3, 50);
  return frost_tests::finish();
}
