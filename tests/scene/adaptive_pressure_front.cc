// Case 3 of the 1D thermo-consolidation (examples/thermo_consolidation/case3.prm, a 1 m column
// loaded by 10 kPa and heated to 50 C at its drained top) to t = 0.032 s, when the pressure front
// has travelled about 0.6 m down while the heat has reached 0.2 m. On 0.04 m cells refined once
// (to 0.02 m) at the top (y > 0.8 m) and by the temperature gradient (1 C/m), the grid misses the
// pressure front and its pressure error is 20% above the uniform 0.02 m grid's (doc/mpm.md, item
// 7a of issue 19). With the pore-pressure-gradient indicator (10 kPa/m) the front's cells refine
// as well: the largest pressure error along the column against Eqs. 58-59, over the load, is no
// larger than the uniform 0.02 m grid's.
#include <algorithm>
#include <cmath>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <string>

#include "../mpm/consolidation_tools.h"

namespace
{
  /// Runs case 3 to t = 0.032 s with @p grid as its Grid subsection; returns the largest
  /// |p - p_exact| / q_s over the points at t = 0.032 s (-1 if the run failed).
  double
  pressure_error(const std::string &name, const std::string &grid)
  {
    std::ofstream(name + ".prm")
        << "include " << FROST_SOURCE_DIR << "/examples/thermo_consolidation/case3.prm\n"
        << "subsection Simulation control\n  set End time = 0.032\nend\n"
        << "subsection Grid\n  set Upper corner = 0.04, 1\n"
        << grid << "end\n"
        << "subsection Output\n  set Directory = " << name << "\n  set Overwrite = true\n"
        << "  set Progress = false\n  set Timer summary = false\n  set Output interval = 0\n"
        << "  set Snapshot times = 0.032\nend\n";
    const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " " + name + ".prm");
    if (!frost_tests::check(r.status == 0, name + ": the run finishes"))
      return -1;
    auto   data  = consolidation::read_csv(name + "/particles_t=0.032.csv");
    double worst = 0;
    for (std::size_t k = 0; k < data["p"].size(); ++k)
    {
      const double depth = consolidation::h - (data["y"][k] - data["uy"][k]);
      const double exact = consolidation::solution(10e3, 50, 0.032, depth).p;
      worst              = std::max(worst, std::abs(data["p"][k] - exact) / 10e3);
    }
    return worst;
  }
} // namespace


int
main()
{
  const double      fine     = pressure_error("fine", "  set Cells = 2, 50\n");
  const std::string adaptive = "  set Cells = 1, 25\n  subsection Adaptive refinement\n"
                               "    set Region = y > 0.8\n    set Temperature gradient = 1\n"
                               "    set Pore pressure gradient = 10e3\n"
                               "    set Maximum level = 1\n    set Initial cycles = 1\n"
                               "    set Interval = 50\n";
  const double      without  = pressure_error("without",
                                        adaptive + "    set Indicators = region, temperature "
                                                         "gradient\n  end\n");
  const double      with     = pressure_error("with",
                                     adaptive + "    set Indicators = region, temperature "
                                                         "gradient, pore pressure gradient\n  end\n");
  std::cout << "largest p error / q_s at t = 0.032 s: uniform 0.02 m " << frost_tests::sig(fine, 2)
            << ", adaptive without the pressure indicator " << frost_tests::sig(without, 2)
            << ", with it " << frost_tests::sig(with, 2) << std::endl;
  frost_tests::check(fine > 0 && fine < 0.01, "the uniform 0.02 m grid is within 1% of the load");
  frost_tests::check(without > fine,
                     "without the indicator the front's error exceeds the fine grid's");
  frost_tests::check(with > 0 && with <= fine,
                     "with the pore-pressure-gradient indicator it is no larger than the fine "
                     "grid's");
  return frost_tests::finish();
}
