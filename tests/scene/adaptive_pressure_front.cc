// Case 3 of the 1D thermo-consolidation (examples/thermo_consolidation/case3.prm, a 1 m column
// loaded by 10 kPa and heated to 50 C at its drained top) to t = 0.032 s, on 0.04 m cells refined
// once (to 0.02 m) at the top (y > 0.8 m) and by the temperature gradient (1 C/m). The load's
// pressure diffuses ten times faster than the heat (sqrt(c t) = 0.28 m against 0.09 m at 0.032
// s), so the temperature gradient refines the cells below the top after the pressure has passed
// them: the largest pressure error at 0.032 s, at 0.6-0.7 m depth, is 20% above the uniform
// 0.02 m grid's (doc/mpm.md, item 7a of issue 19). The pore-pressure-gradient indicator (10
// kPa/m) refines them as the pressure arrives: by t = 0.005 s it has refined a cell more, and
// the largest pressure error at 0.032 s against Eqs. 58-59, over the load, is no larger than the
// uniform 0.02 m grid's. With thresholds low enough to refine ahead of both fields (0.01 C/m,
// 100 Pa/m, every 5 steps) the grid is the fine one by t = 0.005 s (doc/mpm.md: from 0.0005
// s), and its pressure error at 0.032 s is no larger than the fine grid's.
#include <algorithm>
#include <cmath>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <string>

#include "../mpm/consolidation_tools.h"

namespace
{
  struct Result
  {
    double       error = -1; ///< largest |p - p_exact| / q_s over the points at t = 0.032 s
    unsigned int early = 0;  ///< points at t = 0.005 s (no merging: each split adds 12)
  };

  /// Runs case 3 to t = 0.032 s with @p grid as its Grid subsection.
  Result
  run(const std::string &name, const std::string &grid)
  {
    std::ofstream(name + ".prm")
        << "include " << FROST_SOURCE_DIR << "/examples/thermo_consolidation/case3.prm\n"
        << "subsection Simulation control\n  set End time = 0.032\nend\n"
        << "subsection Grid\n  set Upper corner = 0.04, 1\n"
        << grid << "end\n"
        << "subsection Output\n  set Directory = " << name << "\n  set Overwrite = true\n"
        << "  set Progress = false\n  set Timer summary = false\n  set Output interval = 0\n"
        << "  set Snapshot times = 0.005, 0.032\nend\n";
    const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " " + name + ".prm");
    Result     result;
    if (!frost_tests::check(r.status == 0, name + ": the run finishes"))
      return result;
    auto data    = consolidation::read_csv(name + "/particles_t=0.032.csv");
    result.error = 0;
    for (std::size_t k = 0; k < data["p"].size(); ++k)
    {
      const double depth = consolidation::h - (data["y"][k] - data["uy"][k]);
      const double exact = consolidation::solution(10e3, 50, 0.032, depth).p;
      result.error       = std::max(result.error, std::abs(data["p"][k] - exact) / 10e3);
    }
    result.early = consolidation::read_csv(name + "/particles_t=0.005.csv")["p"].size();
    return result;
  }
} // namespace


int
main()
{
  const Result fine = run("fine", "  set Cells = 2, 50\n");
  // 0.04 m cells refined once at the top (y > 0.8 m) and by the gradients given, every
  // @p interval steps; with @p pressure the pore-pressure-gradient indicator too.
  const auto adaptive = [](const std::string &temperature_gradient,
                           const std::string &pressure_gradient,
                           const std::string &interval,
                           const bool         pressure)
  {
    return "  set Cells = 1, 25\n  subsection Adaptive refinement\n"
           "    set Region = y > 0.8\n    set Temperature gradient = " +
           temperature_gradient + "\n    set Pore pressure gradient = " + pressure_gradient +
           "\n    set Maximum level = 1\n    set Initial cycles = 1\n    set Interval = " +
           interval + "\n    set Indicators = region, temperature gradient" +
           (pressure ? ", pore pressure gradient" : "") + "\n  end\n";
  };
  const Result without = run("without", adaptive("1", "10e3", "50", false));
  const Result with    = run("with", adaptive("1", "10e3", "50", true));
  // Thresholds low enough to refine ahead of both fields (doc/mpm.md): the grid is the fine one
  // by t = 0.005 s, and the pressure error at 0.032 s is no larger than the fine grid's.
  const Result ahead = run("ahead", adaptive("0.01", "100", "5", true));
  std::cout << "largest p error / q_s at t = 0.032 s: uniform 0.02 m "
            << frost_tests::sig(fine.error, 2) << ", adaptive without the pressure indicator "
            << frost_tests::sig(without.error, 2) << ", with it " << frost_tests::sig(with.error, 2)
            << std::endl;
  std::cout << "points at t = 0.005 s: without the pressure indicator " << without.early
            << ", with it " << with.early << std::endl;
  std::cout << "refined ahead of both fields: p error " << frost_tests::sig(ahead.error, 3)
            << " (uniform 0.02 m " << frost_tests::sig(fine.error, 3) << "), points at t = 0.005 s "
            << ahead.early << " (uniform 0.02 m " << fine.early << ")" << std::endl;
  frost_tests::check(fine.error > 0 && fine.error < 0.01,
                     "the uniform 0.02 m grid is within 1% of the load");
  frost_tests::check(without.error > fine.error,
                     "without the indicator the error exceeds the fine grid's");
  frost_tests::check(with.early > without.early,
                     "the pore-pressure-gradient indicator refines earlier than the temperature's");
  frost_tests::check(with.error >= 0 && with.error <= fine.error,
                     "with it the error is no larger than the fine grid's");
  frost_tests::check(ahead.early == fine.early,
                     "refined ahead of both fields, the grid is the fine one by t = 0.005 s");
  frost_tests::check(ahead.error >= 0 && ahead.error <= fine.error,
                     "refined ahead of both fields, the pressure error is no larger than the "
                     "fine grid's");
  return frost_tests::finish();
}
