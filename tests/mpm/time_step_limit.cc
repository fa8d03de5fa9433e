// Both sides of the p-wave limit of the explicit stress update (Eq. 20 with doc/paper_notes.md):
// at 0.9 of the printed critical step the consolidating column stays bounded and accurate; a
// step above it is refused with a clear message and nothing written; forced to run at twice the
// limit ('Allow unstable time step') the same column blows up, so the limit is a real one. The
// limit is 0.6 h sqrt(rho_sc / M): Eq. 20 with a Courant factor (doc/paper_notes.md, doc/mpm.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>

#include "consolidation_tools.h"

namespace
{
  using namespace consolidation;

  /// Largest |p| over the probe records (infinite if a value is not finite).
  double
  largest_pressure(const std::string &directory)
  {
    auto   probes = read_csv(directory + "/probes.csv");
    double peak   = 0;
    for (const char *name : {"z04:p", "z10:p", "top:p"})
      for (const double p : probes[name])
        peak = std::isfinite(p) ? std::max(peak, std::abs(p)) : HUGE_VAL;
    return peak;
  }
} // namespace


int
main()
{
  const double      q     = 10e3;
  const std::string frost = FROST_EXECUTABLE;

  // The critical step the run prints.
  std::ofstream("probe_limit.prm") << column("limit", q, 0, 1e-4, 1e-4, "");
  const auto first    = frost_tests::run_command(frost + " probe_limit.prm");
  double     critical = 0;
  const auto at       = first.output.find("critical time step");
  if (at != std::string::npos)
    std::sscanf(first.output.c_str() + at, "critical time step %lf", &critical);
  // 0.6 h sqrt(n_s rho_s / M): the unfrozen state has the lightest skeleton.
  frost_tests::check_close("printed critical step (s)",
                           critical,
                           0.6 * 0.02 * std::sqrt((1 - phi) * rho_s / M),
                           1e-4);

  // 0.9 of it: bounded, and the pressure still within 2% of q_s of Eq. 59.
  std::ofstream("stable.prm") << column("stable", q, 0, 0.0330, 0.9 * critical, "0.032");
  const auto stable = frost_tests::run_command(frost + " stable.prm");
  frost_tests::check(stable.status == 0, "0.9 of the critical step runs");
  // A suddenly applied load: inertia may at most double the response of an elastic column.
  frost_tests::check(largest_pressure("stable") <= 2 * q,
                     "0.9: the pressure stays below twice the load");
  auto   d   = read_csv("stable/particles_t=0.032.csv");
  double e_p = 0;
  for (std::size_t k = 0; k < d["p"].size(); ++k)
    e_p =
        std::max(e_p, std::abs(d["p"][k] - solution(q, 0, 0.032, h - (d["y"][k] - d["uy"][k])).p));
  frost_tests::check(e_p <= 0.02 * q, "0.9: pore pressure at t = 0.032 s within 2% of q_s");

  // Above it: refused before anything is written.
  std::filesystem::remove_all("refused");
  std::ofstream("refused.prm") << column("refused", q, 0, 0.01, 1.1 * critical, "");
  const auto refused = frost_tests::run_command(frost + " refused.prm");
  std::cout << "[1.1 x critical] " << refused.output;
  frost_tests::check(refused.status == 1, "1.1 of the critical step: exit status 1");
  frost_tests::check(!std::filesystem::exists("refused"), "1.1: no output written");

  // Forced beyond it (2 x 0.6 = 1.2 times the p-wave scale of Eq. 20): unstable.
  std::ofstream("forced.prm") << column("forced",
                                        q,
                                        0,
                                        0.05,
                                        2 * critical,
                                        "",
                                        "subsection Mechanics\n  set Allow unstable time step = "
                                        "true\nend\n");
  frost_tests::run_command(frost + " forced.prm");
  frost_tests::check(!(largest_pressure("forced") <= 10 * q),
                     "2 x critical, forced: the pressure grows beyond ten times the load");
  return frost_tests::finish();
}
