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

  /// Largest |p| of the analytical solution of case 2 over depth and 0 < t <= 1 s.
  double
  peak_pressure(const double q_s, const double T_s)
  {
    double peak = 0;
    for (double t = 0.0025; t <= 1; t += 0.0025)
      for (double d = 0; d <= h; d += 0.01)
        peak = std::max(peak, std::abs(solution(q_s, T_s, t, d).p));
    return peak;
  }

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

    double     grain_0 = 0, grain_1 = -1;
    const auto at = r.output.find("Grain mass:");
    if (at != std::string::npos)
      std::sscanf(r.output.c_str() + at,
                  "Grain mass: %lf kg at the start, %lf",
                  &grain_0,
                  &grain_1);
    frost_tests::check(std::abs(grain_1 - grain_0) <= 1e-12 * grain_0,
                       name + ": grain mass conserved to 1e-12");

    const double scale = q_s > 0 ? q_s : peak_pressure(q_s, T_s);
    for (const double t : {0.032, 0.1})
    {
      char file[64];
      std::snprintf(file, sizeof(file), "%s/particles_t=%g.csv", name.c_str(), t);
      auto         d   = read_csv(file);
      double       e_p = 0, e_T = 0, y_top = -1, u_top = 0, depth_top = 0;
      unsigned int n_top = 0;
      for (std::size_t k = 0; k < d["y"].size(); ++k)
        y_top = std::max(y_top, d["y"][k] - d["uy"][k]);
      for (std::size_t k = 0; k < d["y"].size(); ++k)
      {
        const double y0    = d["y"][k] - d["uy"][k];
        const auto   exact = solution(q_s, T_s, t, h - y0);
        e_p                = std::max(e_p, std::abs(d["p"][k] - exact.p));
        e_T                = std::max(e_T, std::abs(d["T"][k] - exact.T));
        if (y0 > y_top - 1e-9)
        {
          u_top += d["uy"][k];
          depth_top += h - y0;
          ++n_top;
        }
      }
      frost_tests::check(n_top > 0, name + ": snapshot at t = " + frost_tests::sig(t, 2));
      if (n_top == 0)
        continue;
      u_top /= n_top;
      depth_top /= n_top;
      const double      u_exact = solution(q_s, T_s, t, depth_top).u;
      const std::string at_t    = name + ", t = " + frost_tests::sig(t, 2);
      frost_tests::check(e_p <= 0.02 * scale, at_t + ": pore pressure within 2% of the load scale");
      if (T_s > 0)
        frost_tests::check(e_T <= 0.005 * T_s, at_t + ": temperature within 0.5% of T_s");
      if (number != 3)
        frost_tests::check(std::abs(u_top - u_exact) <= 0.02 * std::abs(u_exact),
                           at_t + ": displacement of the top points within 2%");
      else
        frost_tests::check(std::abs(u_top - u_exact) <= 0.02 * q_s * h / M,
                           at_t + ": displacement of the top points within 2% of q_s h / M");
    }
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
