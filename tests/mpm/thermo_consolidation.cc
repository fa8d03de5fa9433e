// The 1D non-isothermal consolidation of the paper's Sec. 6.1 (cases 1-3 of doc/paper_notes.md),
// shortened to t = 0.1 s: Frost against the analytical solution (Eqs. 58-60) at the snapshots
// 0.032 s and 0.1 s. Pore pressure within 2% of the load scale (q_s, or the peak pressure of
// case 2), temperature within 0.5% of T_s, displacement of the top points within 2% (case 3,
// whose displacement passes through zero, against 2% of q_s h / M). Grains are conserved exactly.
// Case 3 runs twice: in the grid that ends at the column's surface, and with room above it (grid
// to y = 1.2 m, 'Region = y < 1'): there the surcharge acts on the free surface and the surface is
// drained and heated through the nodes 'where(y >= 1)', and the same bounds hold.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include "consolidation_tools.h"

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
  replace(std::string &text, const std::string &from, const std::string &to)
  {
    const auto at = text.find(from);
    if (at == std::string::npos)
      throw std::runtime_error("not in the scene text: " + from);
    text.replace(at, from.size(), to);
  }

  void
  run_case(const int number, const double q_s, const double T_s, const bool room_above = false)
  {
    const std::string directory = "case" + std::to_string(number) + (room_above ? "_room" : "");
    const std::string file      = directory + ".prm";
    std::string       text      = column(directory, q_s, T_s, 0.1, 1e-4, "0.032, 0.1");
    if (room_above)
    {
      replace(text,
              "set Upper corner = 0.02, 1\n  set Cells = 1, 50",
              "set Upper corner = 0.02, 1.2\n  set Cells = 1, 60");
      replace(text, "set Pore pressure = top: 0", "set Pore pressure = where(y > 1 - 1e-9): 0");
      replace(text,
              "set Fixed temperature = top: ",
              "set Fixed temperature = where(y > 1 - 1e-9): ");
      text += "subsection Material points\n  set Region = y < 1\nend\n";
    }
    std::ofstream(file) << text;
    const auto        r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " " + file);
    const std::string label =
        "case " + std::to_string(number) + (room_above ? " (room above)" : "");
    frost_tests::check(r.status == 0, label + " runs");

    double     grain_0 = 0, grain_1 = -1;
    const auto at = r.output.find("Grain mass:");
    if (at != std::string::npos)
      std::sscanf(r.output.c_str() + at,
                  "Grain mass: %lf kg at the start, %lf",
                  &grain_0,
                  &grain_1);
    frost_tests::check(std::abs(grain_1 - grain_0) <= 1e-12 * grain_0,
                       label + ": grain mass conserved to 1e-12");

    const double scale = q_s > 0 ? q_s : peak_pressure(q_s, T_s);
    for (const double t : {0.032, 0.1})
    {
      char name[64];
      std::snprintf(name, sizeof(name), "%s/particles_t=%g.csv", directory.c_str(), t);
      auto         d   = read_csv(name);
      double       e_p = 0, e_T = 0, y_top = -1, u_top = 0;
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
          ++n_top;
        }
      }
      u_top /= n_top;
      const double      u_exact = solution(q_s, T_s, t, h - y_top).u;
      const std::string at_t    = label + ", t = " + frost_tests::sig(t, 2);
      frost_tests::check(e_p <= 0.02 * scale,
                         at_t + ": pore pressure error below 2% of the load scale");
      if (T_s > 0)
        frost_tests::check(e_T <= 0.005 * T_s, at_t + ": temperature error below 0.5% of T_s");
      if (number != 3)
        frost_tests::check_close(at_t + ": displacement of the top points", u_top, u_exact, 0.02);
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
  run_case(3, 10e3, 50, true);
  return frost_tests::finish();
}
