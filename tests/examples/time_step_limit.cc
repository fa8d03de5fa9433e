// examples/time_step_limit: column.prm.in (the drained column of Sec. 6.1 under a further 10 kPa,
// GIMP, with hydraulics) instantiated as run.sh does, at two of its time steps, as fractions f of
// the p-wave scale h sqrt(rho_sc / M) of Eq. 20:
// - f = 0.6, the Courant factor Frost applies: the top settles by less than the drained final
//   settlement q_s h / M, which consolidation approaches from below;
// - f = 1.0, beyond the measured onset (0.7-0.8, doc/mpm.md): the column blows up, its top moving
//   by more than ten times that settlement (or the run stops on a non-finite state).
#include <cmath>
#include <cstdio>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <sstream>
#include <string>

#include "../mpm/consolidation_tools.h"

namespace
{
  /// The largest |u_y| of the probe near the loaded top (NaN if the run did not finish).
  double
  largest_settlement(const double f)
  {
    std::ifstream in(std::string(FROST_SOURCE_DIR) + "/examples/time_step_limit/column.prm.in");
    std::ostringstream text;
    text << in.rdbuf();
    std::string prm = text.str();
    // rho_sc and M of the column: n_s rho_s with n_s = 0.8353, and M = lambda + 2 G = 23.53 MPa.
    const double h = 0.02, dt = f * h * std::sqrt(0.8353 * 2650 / 23.53e6);
    char         dt_text[32];
    std::snprintf(dt_text, sizeof(dt_text), "%.10g", dt);
    const std::string out = "column_" + std::to_string(f).substr(0, 3);
    for (const auto &[key, value] : {std::pair<std::string, std::string>{"DT", dt_text},
                                     {"OUT", out},
                                     {"SHAPE", "GIMP"},
                                     {"HYDRAULICS", "true"}})
    {
      const auto at = prm.find(key);
      if (at == std::string::npos)
        frost_tests::check(false, "column.prm.in has the placeholder " + key);
      else
        prm.replace(at, key.size(), value);
    }
    std::ofstream(out + ".prm") << prm;
    const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " " + out + ".prm");
    if (r.status != 0)
      return std::nan("");
    auto   probes = consolidation::read_table(out + "/probes.csv");
    double u      = 0;
    for (const double v : probes["c:uy"])
      u = std::isfinite(u) && std::isfinite(v) ? std::max(u, std::abs(v)) : std::nan("");
    return u;
  }
} // namespace


int
main()
{
  const double settlement = 10e3 * 1.0 / 23.53e6; // q_s h / M
  const double stable = largest_settlement(0.6), unstable = largest_settlement(1.0);
  frost_tests::check(stable > 0 && stable < settlement,
                     "f = 0.6: the top settles by less than q_s h / M");
  frost_tests::check(!std::isfinite(unstable) || unstable > 10 * settlement,
                     "f = 1.0: the column blows up");
  return frost_tests::finish();
}
