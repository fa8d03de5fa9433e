// examples/rve_oedometer with 60 grains instead of 400 and two loading increments instead of four:
// the RVE laboratory prepares the packing to the example's 100 kPa and compresses it with zero
// lateral strain. What the example shows:
// - the prepared packing carries the target pressure (mean stress within 1% of -100 kPa);
// - the lateral strain stays zero and the vertical stress grows in compression with each
//   increment;
// - the fitted constrained modulus is the one the contact law was calibrated to (doc/dem.md: the
//   paper's M = 23.53 MPa) within 15% (a 60-grain packing is not the 400-grain one), and
//   0 < lambda < M (a lateral stress ratio K_0 = lambda / M between 0 and 1).
#include <cstdio>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <string>

#include "../mpm/consolidation_tools.h"

int
main()
{
  const std::string folder = std::string(FROST_SOURCE_DIR) + "/examples/rve_oedometer/";
  std::ofstream("reduced.prm") << "include " << folder << "oedometer.prm\n"
                               << "subsection RVE laboratory\n  set Final strain = 2e-4\n"
                               << "  set Snapshots = false\nend\n"
                               << "subsection DEM RVE\n  subsection Packing\n"
                               << "    set Number of grains = 60\n    set Save packing to =\n"
                               << "  end\nend\n"
                               << "subsection Output\n  set Directory = results\n"
                               << "  set Overwrite = true\n  set Progress = false\n"
                               << "  set Timer summary = false\nend\n";
  const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " reduced.prm");
  frost_tests::check(r.status == 0, "the reduced example runs");

  auto       test = consolidation::read_table("results/rve_test.csv");
  const auto n    = test["syy"].size();
  frost_tests::check(n == 3, "the prepared state and two loading increments are recorded");
  if (n != 3)
    return frost_tests::finish();
  frost_tests::check(std::abs(test["sigma_v"][0] + 1e5) <= 1e3,
                     "the prepared packing carries the target pressure (1%)");
  bool lateral = true, monotone = true;
  for (std::size_t k = 1; k < n; ++k)
  {
    lateral &= test["eps_xx"][k] == 0;
    monotone &= test["syy"][k] < test["syy"][k - 1];
  }
  frost_tests::check(lateral, "the lateral strain stays zero");
  frost_tests::check(monotone, "the vertical stress grows in compression with each increment");

  double     M = 0, lambda = 0;
  const auto at = r.output.find("constrained modulus M = ");
  if (at != std::string::npos)
    std::sscanf(r.output.c_str() + at, "constrained modulus M = %lf Pa, lambda = %lf", &M, &lambda);
  frost_tests::check_close("constrained modulus M (Pa)", M, 23.53e6, 0.15, 0, 2);
  frost_tests::check(lambda > 0 && lambda < M, "0 < lambda < M");
  return frost_tests::finish();
}
