// Bad input to 'DEM RVE where needed' (issue 18) is refused with one clear message naming the
// entry, exit status 1 and nothing written, before any packing is prepared: a negative
// neighbourhood distance, an ice-saturation threshold of 1, an unknown criterion, a region that
// does not parse, a scene with phase change whose criteria cannot see the soil freeze, and a
// softening shear strain past the strains a packing survives.
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <string>

namespace
{
  const std::string results = "bad_promotion_results";

  std::string
  write_file(const std::string &name, const std::string &where, const std::string &more = "")
  {
    std::ofstream(name) << "subsection Grid\n  set Cells = 2, 4\nend\n"
                        << "subsection Mechanics\n  set Enabled = true\n"
                        << "  set Solid velocity = bottom: x = 0, y = 0\nend\n"
                        << "subsection Material\n  set Effective stress model = DEM RVE where "
                        << "needed\nend\n"
                        << "subsection DEM RVE\n  subsection Where needed\n"
                        << where << "  end\nend\n"
                        << "subsection Output\n  set Directory = " << results
                        << "\n  set Progress = false\n  set Timer summary = false\nend\n"
                        << more;
    return name;
  }

  void
  expect_refused(const std::string &label, const std::string &file, const std::string &names)
  {
    std::filesystem::remove_all(results);
    const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " " + file);
    std::cout << "[" << label << "] " << r.output;
    frost_tests::check(r.status == 1, label + ": exit status 1");
    frost_tests::check(r.output.find(names) != std::string::npos,
                       label + ": the message names '" + names + "'");
    frost_tests::check(r.output.find("Preparing the RVE packing") == std::string::npos,
                       label + ": refused before a packing is prepared");
    frost_tests::check(!std::filesystem::exists(results), label + ": no output written");
  }
} // namespace


int
main()
{
  expect_refused("negative neighbourhood distance",
                 write_file("p1.prm", "    set Neighbourhood distance = -0.5\n"),
                 "Neighbourhood distance");
  expect_refused("ice saturation threshold of 1",
                 write_file("p2.prm", "    set Ice saturation = 1\n"),
                 "Where needed/Ice saturation");
  expect_refused("unknown criterion",
                 write_file("p3.prm", "    set Criteria = ice saturation, porosity\n"),
                 "Criteria");
  expect_refused("region that does not parse",
                 write_file("p4.prm", "    set Criteria = region\n    set Region = x <* 2\n"),
                 "Where needed/Region");
  expect_refused("phase change without a freezing criterion",
                 write_file("p5.prm",
                            "    set Criteria = strain\n",
                            "subsection Material\n  set Phase change = true\nend\n"),
                 "Where needed/Criteria");
  expect_refused("softening strain beyond failure",
                 write_file("p6.prm", "    set Softening shear strain = 0.1\n"),
                 "Where needed/Softening shear strain");
  return frost_tests::finish();
}
