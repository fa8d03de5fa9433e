// Bad material input is refused with one clear message, exit status 1 and nothing written: a
// 'Material points/Material id' that is not one of the materials (out of range, not an integer),
// and an 'Effective stress model' that is not registered. Under MPI the message is printed once.
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <string>

namespace
{
  const std::string results = "bad_materials_results";

  std::string
  write_file(const std::string &name, const std::string &body)
  {
    std::ofstream(name) << "subsection Grid\n  set Cells = 2, 4\nend\n"
                        << "subsection Mechanics\n  set Enabled = true\n"
                        << "  set Solid velocity = bottom: x = 0, y = 0\nend\n"
                        << "subsection Output\n  set Directory = " << results
                        << "\n  set Progress = false\n  set Timer summary = false\nend\n"
                        << body;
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
    frost_tests::check(!std::filesystem::exists(results), label + ": no output written");
  }
} // namespace


int
main()
{
  expect_refused("material id out of range",
                 write_file("m1.prm",
                            "subsection Material points\n  set Material id = y > 0.5 ? 2 : 0\n"
                            "end\nsubsection Material\n  set Effective stress model = linear "
                            "thermo-elastic, linear thermo-elastic\nend\n"),
                 "Material points/Material id");
  expect_refused("material id not an integer",
                 write_file("m2.prm", "subsection Material points\n  set Material id = 0.5\nend\n"),
                 "allowed are the integers 0 to 0");
  expect_refused("unknown effective-stress model",
                 write_file("m3.prm",
                            "subsection Material\n  set Effective stress model = linear "
                            "thermo-elastic, plastic\nend\n"),
                 "Effective stress model");
  // A valid two-material file runs.
  std::filesystem::remove_all(results);
  const auto ok = frost_tests::run_command(
      std::string(FROST_EXECUTABLE) + " " +
      write_file("m4.prm",
                 "subsection Simulation control\n  set End time = 1e-3\n  set Time step = 1e-4\n"
                 "end\nsubsection Material points\n  set Material id = y > 0.5 ? 1 : 0\nend\n"
                 "subsection Material\n  set Effective stress model = linear thermo-elastic, "
                 "linear thermo-elastic\nend\n"));
  frost_tests::check(ok.status == 0, "a scene of two materials runs");
  std::filesystem::remove_all(results);
  return frost_tests::finish();
}
