// examples/rve_biaxial with a 60-grain packing instead of 400 and 1% axial strain instead of 5%:
// prepare.prm, then unfrozen.prm and medium_S0.5.prm on that packing, each read as it is with
// only its size, length and output overridden. What the example shows:
// - frozen to S_c = 1/2 at constant pressure, the RVE heaves as Eq. 45 requires of a packing that
//   keeps its solid fraction: eps_v = phi_0 S_c / (1 - phi_0 - S_c) (doc/dem.md), within 2%;
// - the confining pressure is held through the loading (sigma_xx within 2% of -100 kPa);
// - the unfrozen RVE has no bonds, the frozen one is bonded and carries a larger peak
//   deviatoric stress.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <string>

#include "../mpm/consolidation_tools.h"

namespace
{
  const std::string folder = std::string(FROST_SOURCE_DIR) + "/examples/rve_biaxial/";

  std::string
  output(const std::string &directory)
  {
    return "subsection Output\n  set Directory = " + directory +
           "\n  set Overwrite = true\n  set Progress = false\n  set Timer summary = false\nend\n";
  }

  /// Runs @p example on the prepared packing; its rve_test.csv.
  consolidation::Table
  run_biaxial(const std::string &example, const std::string &directory)
  {
    const std::string packing =
        (std::filesystem::current_path() / "packing" / "packing.state").string();
    const std::string file = directory + ".prm";
    std::ofstream(file) << "include " << folder << example << "\n"
                        << "subsection RVE laboratory\n  set Final strain = 0.01\n"
                        << "  set Freezing increments = 10\nend\n"
                        << "subsection DEM RVE\n  subsection Packing\n    set Packing file = "
                        << packing << "\n  end\nend\n"
                        << output(directory);
    const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " " + file);
    frost_tests::check(r.status == 0, example + " runs on the prepared packing");
    return consolidation::read_table(directory + "/rve_test.csv");
  }

  double
  peak(const std::vector<double> &v)
  {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  }
} // namespace


int
main()
{
  std::ofstream("prepare.prm") << "include " << folder << "prepare.prm\n"
                               << "subsection RVE laboratory\n  set Snapshots = false\nend\n"
                               << "subsection DEM RVE\n  subsection Packing\n"
                               << "    set Number of grains = 60\n  end\nend\n"
                               << output("packing");
  const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " prepare.prm");
  frost_tests::check(r.status == 0 && std::filesystem::exists("packing/packing.state"),
                     "prepare.prm saves the packing");

  auto unfrozen = run_biaxial("unfrozen.prm", "unfrozen");
  auto frozen   = run_biaxial("medium_S0.5.prm", "medium_S0.5");
  if (frozen["sxx"].empty() || unfrozen["sxx"].empty())
    return frost_tests::finish();

  // The prepared state is the first row, the frozen one the row of the stage 'frozen'.
  const double phi_0 = frozen["porosity"][0];
  const auto  &stage = frozen.text["stage"];
  const auto   end_of_freezing =
      static_cast<std::size_t>(std::find(stage.begin(), stage.end(), "frozen") - stage.begin());
  frost_tests::check(end_of_freezing < stage.size(), "the frozen state is recorded");
  if (end_of_freezing == stage.size())
    return frost_tests::finish();
  const double S_c = frozen["S_c"][end_of_freezing];
  frost_tests::check_close("eps_v frozen to S_c = " + frost_tests::sig(S_c, 2),
                           frozen["eps_v"][end_of_freezing],
                           phi_0 * S_c / (1 - phi_0 - S_c),
                           0.02,
                           0,
                           2);

  bool held = true;
  for (auto *test : {&unfrozen, &frozen})
    for (std::size_t k = 0; k < (*test)["sxx"].size(); ++k)
      if (test->text["stage"][k] == "loading")
        held &= std::abs((*test)["sxx"][k] + 1e5) <= 2e3;
  frost_tests::check(held, "the confining pressure is held through the loading (2%)");
  frost_tests::check(peak(unfrozen["bonds"]) == 0 && frozen["bonds"].back() > 0,
                     "the unfrozen RVE has no bonds, the frozen one is bonded");
  frost_tests::check(peak(frozen["sigma_d"]) > peak(unfrozen["sigma_d"]),
                     "the frozen RVE carries the larger peak deviatoric stress");
  return frost_tests::finish();
}
