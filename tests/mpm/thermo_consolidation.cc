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

    check_case(label, directory, number, q_s, T_s, r.output);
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
