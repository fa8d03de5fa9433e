// Bad input is refused with one clear message, exit status 1 and nothing written: unknown entry or
// subsection, a value outside its pattern, a missing file, a malformed expression, an occupied
// output directory, an entry that only the RVE laboratory reads ('Save packing to') in an MPM
// scene. Under MPI the message is printed once.
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <iterator>
#include <string>

namespace
{
  const std::string results = "bad_input_results";

  std::string
  write_file(const std::string &name, const std::string &body)
  {
    std::ofstream(name) << "subsection Output\n  set Directory = " << results
                        << "\n  set Progress = false\n  set Timer summary = false\nend\n"
                        << body;
    return name;
  }

  void
  expect_refused(const std::string &label, const std::string &command)
  {
    std::filesystem::remove_all(results);
    const auto r = frost_tests::run_command(command);
    std::cout << "[" << label << "] " << r.output;
    frost_tests::check(r.status == 1, label + ": exit status 1");
    frost_tests::check(!std::filesystem::exists(results), label + ": no output written");
  }
} // namespace


int
main()
{
  const std::string frost = FROST_EXECUTABLE;

  expect_refused("unknown entry",
                 frost + " " + write_file("b1.prm", "subsection Grid\n  set Cels = 4, 4\nend\n"));
  expect_refused("unknown subsection",
                 frost + " " + write_file("b2.prm", "subsection Gird\n  set Cells = 4, 4\nend\n"));
  expect_refused("value outside pattern",
                 frost + " " + write_file("b3.prm", "subsection Grid\n  set Cells = 4, 0\nend\n"));
  expect_refused("malformed line",
                 frost + " " + write_file("b4.prm", "subsection Grid\n  sett Cells = 4\nend\n"));
  expect_refused("unbalanced subsection", frost + " " + write_file("b5.prm", "subsection Grid\n"));
  expect_refused("missing file", frost + " does_not_exist.prm");
  expect_refused("malformed expression",
                 frost + " " +
                     write_file("b6.prm",
                                "subsection Material points\n  set Initial temperature = "
                                "5 - 5*sin(2*pi*t\nend\n"));
  expect_refused(
      "unknown variable",
      frost + " " +
          write_file("b7.prm", "subsection Material points\n  set Region = y < h\nend\n"));
  expect_refused("inverted grid corners",
                 frost + " " +
                     write_file("b8.prm", "subsection Grid\n  set Upper corner = 1, -1\nend\n"));
  expect_refused("invalid --print-parameters format", frost + " --print-parameters html");
  expect_refused("time step above the critical heat-conduction step",
                 frost + " " +
                     write_file("b15.prm",
                                "subsection Grid\n  set Upper corner = 0.02, 1\n  set Cells = 1, "
                                "50\nend\nsubsection Heat transfer\n  set Enabled = true\nend\n"
                                "subsection Simulation control\n  set Time step = 1000\nend\n"));
  expect_refused(
      "bad boundary in a fixed temperature",
      frost + " " +
          write_file("b16.prm",
                     "subsection Heat transfer\n  set Fixed temperature = 7: 50\nend\n"));
  expect_refused(
      "malformed traction expression",
      frost + " " +
          write_file("b17.prm",
                     "subsection Mechanics\n  set Traction = top: 0, -1e5*sin(t\nend\n"));
  expect_refused(
      "unknown boundary region",
      frost + " " +
          write_file("b18.prm", "subsection Hydraulics\n  set Pore pressure = roof: 0\nend\n"));
  expect_refused(
      "bad expression in a node set",
      frost + " " +
          write_file("b18w.prm",
                     "subsection Hydraulics\n  set Pore pressure = where(y >* 1): 0\nend\n"));
  expect_refused("undrained free surface",
                 frost + " " +
                     write_file("b18f.prm",
                                "subsection Material points\n  set Region = y < 0.5\nend\n"
                                "subsection Mechanics\n  set Enabled = true\n"
                                "  set Solid velocity = bottom: x = 0, y = 0; left: x = 0; "
                                "right: x = 0\nend\n"
                                "subsection Hydraulics\n  set Enabled = true\n"
                                "  set Pore pressure = top: 0\nend\n"));
  expect_refused("traction on a segment",
                 frost + " " +
                     write_file("b19.prm",
                                "subsection Mechanics\n  set Traction = segment(0, 0, 1, 1): 0, "
                                "1\nend\n"));
  expect_refused(
      "velocity component that does not exist",
      frost + " " +
          write_file("b20.prm",
                     "subsection Mechanics\n  set Solid velocity = bottom: z = 0\nend\n"));
  expect_refused("malformed probe",
                 frost + " " +
                     write_file("b21.prm", "subsection Output\n  set Probes = M0 = 0\nend\n"));
  expect_refused("a sealed face that moves freely",
                 frost + " " +
                     write_file("b22.prm",
                                "subsection Mechanics\n  set Enabled = true\n  set Solid velocity "
                                "= bottom: y = 0; left: x = 0; right: x = 0\nend\nsubsection "
                                "Hydraulics\n  set Enabled = true\nend\n"));
  expect_refused("initial temperature that is not finite",
                 frost + " " +
                     write_file("b23.prm",
                                "subsection Material points\n  set Initial temperature = "
                                "sqrt(x - 1)\nend\n"));
  expect_refused("porosity of 1",
                 frost + " " +
                     write_file("b24.prm", "subsection Material\n  set Porosity = 1\nend\n"));
  expect_refused(
      "zero water bulk modulus",
      frost + " " +
          write_file("b25.prm", "subsection Material\n  set Water bulk modulus = 0\nend\n"));
  expect_refused("unknown scene", frost + " " + write_file("b11.prm", "set Scene = lab\n"));

  // RVE packing files: missing, corrupted, and a freezing target the packing cannot reach.
  const std::string lab = "set Scene = rve laboratory\n";
  expect_refused("missing packing file",
                 frost + " " +
                     write_file("b12.prm",
                                lab + "subsection DEM RVE\n  subsection Packing\n    set Packing "
                                      "file = no_such.state\n  end\nend\n"));
  {
    std::filesystem::remove_all("packing_dir");
    std::ofstream("prepare.prm")
        << lab
        << "subsection RVE laboratory\n  set Test = none\n  set Snapshots = false\nend\n"
           "subsection DEM RVE\n  subsection Packing\n    set Number of grains = 30\n    set Save "
           "packing to = packing.state\n  end\nend\nsubsection Output\n  set Directory = "
           "packing_dir\n  set Progress = false\n  set Timer summary = false\nend\n";
    const auto made = frost_tests::run_command(frost + " prepare.prm");
    frost_tests::check(made.status == 0, "a packing file is prepared");
    std::string bytes;
    {
      std::ifstream in("packing_dir/packing.state", std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    bytes[bytes.size() / 3] ^= 0x40;
    std::ofstream("corrupted.state", std::ios::binary) << bytes;
  }
  expect_refused("corrupted packing file",
                 frost + " " +
                     write_file("b13.prm",
                                lab + "subsection DEM RVE\n  subsection Packing\n    set Packing "
                                      "file = corrupted.state\n  end\nend\n"));
  expect_refused("freezing target beyond the packing's pore space",
                 frost + " " +
                     write_file("b14.prm",
                                lab + "subsection RVE laboratory\n  set Ice saturation = 0.9\nend\n"
                                      "subsection DEM RVE\n  subsection Packing\n    set Packing "
                                      "file = packing_dir/packing.state\n  end\nend\n"));
  expect_refused("packing to save in an MPM scene",
                 frost + " " +
                     write_file("b15.prm",
                                "subsection DEM RVE\n  subsection Packing\n    set Save packing "
                                "to = packing.state\n  end\nend\n"));

  // A bad file under two MPI ranks: the message appears exactly once.
  {
    std::filesystem::remove_all(results);
    const auto r =
        frost_tests::run_command(std::string(FROST_MPIEXEC) + " -np 2 " + frost + " " +
                                 write_file("b9.prm", "subsection Grid\n  set Cels = 4, 4\nend\n"));
    std::size_t count = 0;
    for (std::size_t pos = r.output.find("frost: error:"); pos != std::string::npos;
         pos             = r.output.find("frost: error:", pos + 1))
      ++count;
    frost_tests::check(count == 1, "two ranks: the message is printed once");
    frost_tests::check(r.status != 0, "two ranks: non-zero exit status");
    frost_tests::check(!std::filesystem::exists(results), "two ranks: no output written");
  }

  // An occupied output directory is not overwritten unless the user says so.
  {
    std::filesystem::remove_all(results);
    std::filesystem::create_directories(results);
    std::ofstream(results + "/earlier_result.txt") << "keep me\n";
    const auto r = frost_tests::run_command(frost + " " + write_file("b10.prm", ""));
    std::cout << "[occupied output directory] " << r.output;
    frost_tests::check(r.status == 1, "occupied output directory: exit status 1");
    frost_tests::check(std::filesystem::exists(results + "/earlier_result.txt") &&
                           std::distance(std::filesystem::directory_iterator(results),
                                         std::filesystem::directory_iterator()) == 1,
                       "occupied output directory: left untouched");
    std::filesystem::remove_all(results);
  }

  // --validate parses only.
  {
    const auto r = frost_tests::run_command(frost + " --validate " + write_file("ok.prm", ""));
    std::cout << "[validate] " << r.output;
    frost_tests::check(r.status == 0 && !std::filesystem::exists(results),
                       "--validate: exit 0, nothing written");
  }
  return frost_tests::finish();
}
