// Bad input to 'Grid/Adaptive refinement' (issue 19) is refused with one clear message naming the
// entry, exit status 1 and nothing written: levels out of order, an initial grid outside the
// levels, a band out of order, an unknown indicator, a region that does not parse, a level function
// that does not parse or is not finite somewhere in the initial grid (refused before the first
// output), a maximum level whose cells could not hold a point without splitting, gradient
// indicators with one point per cell and the pore-pressure indicator without hydraulics.
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <string>

namespace
{
  const std::string results = "bad_refinement_results";

  std::string
  write_file(const std::string &name, const std::string &adaptive, const std::string &more = "")
  {
    std::ofstream(name) << "subsection Grid\n  set Cells = 2, 4\n"
                        << "  subsection Adaptive refinement\n"
                        << adaptive << "  end\nend\n"
                        << "subsection Heat transfer\n  set Enabled = true\nend\n"
                        << "subsection Simulation control\n  set End time = 0.01\n"
                        << "  set Time step = 1e-3\nend\n"
                        << "subsection Output\n  set Directory = " << results
                        << "\n  set Progress = false\n  set Timer summary = false\nend\n"
                        << more;
    return name;
  }

  const std::string refine = "    set Indicators = temperature gradient\n"
                             "    set Maximum level = 2\n";

  void
  expect_refused(const std::string &label, const std::string &file, const std::string &names)
  {
    std::filesystem::remove_all(results);
    const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " " + file);
    std::cout << "[" << label << "] " << r.output;
    frost_tests::check(r.status == 1, label + ": exit status 1");
    frost_tests::check(r.output.find(names) != std::string::npos,
                       label + ": the message names '" + names + "'");
    frost_tests::check(r.output.find("error") == r.output.rfind("error"), label + ": one message");
    frost_tests::check(!std::filesystem::exists(results), label + ": no output written");
  }
} // namespace


int
main()
{
  expect_refused("levels out of order",
                 write_file("r1.prm",
                            "    set Indicators = temperature gradient\n"
                            "    set Minimum level = 2\n    set Maximum level = 1\n"),
                 "Minimum level");
  expect_refused(
      "initial grid above the maximum level",
      write_file("r2.prm", refine, "subsection Grid\n  set Global refinements = 3\nend\n"),
      "Global refinements");
  expect_refused("band out of order",
                 write_file("r3.prm", refine + "    set Ice saturation band = 0.9, 0.1\n"),
                 "Ice saturation band");
  expect_refused("unknown indicator",
                 write_file("r4.prm", "    set Indicators = temperature gradient, porosity\n"),
                 "Indicators");
  expect_refused("region that does not parse",
                 write_file("r5.prm",
                            "    set Indicators = region\n    set Region = y <* 2\n"
                            "    set Maximum level = 1\n"),
                 "Adaptive refinement/Region");
  expect_refused("level function that does not parse",
                 write_file("r8.prm",
                            "    set Indicators = level function\n    set Level function = 1 +\n"
                            "    set Maximum level = 1\n"),
                 "Adaptive refinement/Level function");
  expect_refused("level function not finite in the grid",
                 write_file("r9.prm",
                            "    set Indicators = level function\n"
                            "    set Level function = 1 / (y - 0.625)\n"
                            "    set Maximum level = 1\n"),
                 "Adaptive refinement/Level function");
  expect_refused("cells without a point",
                 write_file("r6.prm",
                            "    set Indicators = temperature gradient\n"
                            "    set Maximum level = 2\n    set Split points = false\n"),
                 "Maximum level");
  expect_refused("gradient with one point per cell",
                 write_file("r7.prm",
                            refine,
                            "subsection Material points\n  set Points per cell direction = 1\n"
                            "end\n"),
                 "Points per cell direction");
  expect_refused("pore pressure gradient without hydraulics",
                 write_file("r10.prm",
                            "    set Indicators = pore pressure gradient\n"
                            "    set Maximum level = 1\n"),
                 "Hydraulics/Enabled");
  return frost_tests::finish();
}
