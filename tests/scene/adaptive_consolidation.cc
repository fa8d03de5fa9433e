// Case 3 of the 1D thermo-consolidation (examples/thermo_consolidation/case3.prm) on 0.04 m cells
// that refine to 0.02 m where the temperature changes by more than 20 C/m across a cell (the
// thermal front from the heated, drained top), every 50 steps, to t = 0.1 s. The column settles
// under its load, so its top leaves the grid's top face by a few micrometres: the checks that a
// mesh change repeats must not take that for a new free surface (they refused the run with "a
// free surface facing the grid's 'top' face" before). Checked: the run finishes, the grid adapted
// during it, the grain mass is kept exactly, and the top has settled.
#include <cstdio>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <string>

int
main()
{
  std::ofstream("reduced.prm")
      << "include " << FROST_SOURCE_DIR << "/examples/thermo_consolidation/case3.prm\n"
      << "subsection Simulation control\n  set End time = 0.1\nend\n"
      << "subsection Grid\n  set Upper corner = 0.04, 1\n  set Cells = 1, 25\n"
      << "  subsection Adaptive refinement\n    set Indicators = temperature gradient\n"
      << "    set Temperature gradient = 20\n    set Maximum level = 1\n"
      << "    set Interval = 50\n  end\nend\n"
      << "subsection Output\n  set Directory = results\n  set Overwrite = true\n"
      << "  set Progress = false\n  set Timer summary = false\n  set Snapshot times =\n"
      << "  set Output interval = 0\n  set Probes = top = 0.01, 1\nend\n";
  const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " reduced.prm");
  frost_tests::check(r.status == 0, "the run finishes");
  unsigned int n = 0;
  const auto   a = r.output.find("Adaptive refinement: ");
  if (a != std::string::npos)
    std::sscanf(r.output.c_str() + a, "Adaptive refinement: %u adaptations", &n);
  frost_tests::check(n >= 1, "the grid adapted during the run");
  double     start = 0, now = -1;
  const auto g = r.output.find("Grain mass: ");
  if (g != std::string::npos)
    std::sscanf(r.output.c_str() + g, "Grain mass: %lf kg at the start, %lf kg now", &start, &now);
  frost_tests::check(start > 0 && now == start, "the grain mass is kept exactly");
  std::ifstream in("results/probes.csv");
  std::string   line, last;
  while (std::getline(in, line))
    last = line;
  double t = 0, ux = 0, uy = 0;
  std::sscanf(last.c_str(), "%lf,%lf,%lf", &t, &ux, &uy);
  frost_tests::check(t > 0.099 && uy < 0, "the top has settled by t = 0.1 s");
  return frost_tests::finish();
}
