// A value that is not finite stops the run with one message naming the field, the point, its
// position and the time, exit status 4, and nothing of that step written: a column whose fixed
// top temperature turns into NaN (sqrt of a negative number) after t = 0.00055 s. The probes
// written up to the step before are finite, and the run stops at the first step whose state
// holds the NaN. A non-finite initial state is refused as bad input (exit 1, nothing written).
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <iterator>
#include <string>

namespace
{
  const std::string body = R"(subsection Grid
  set Upper corner = 0.2, 2
  set Cells        = 1, 10
end
subsection Material points
  set Initial temperature = INITIAL
end
subsection Material
  set Porosity           = 0.3
  set Grain conductivity = 7.56864e7
  set Water conductivity = 1.89216e7
  set Ice conductivity   = 6.93792e7
end
subsection Heat transfer
  set Enabled           = true
  set Fixed temperature = top: -5 + sqrt(0.00055 - t)
end
subsection Simulation control
  set End time  = 0.01
  set Time step = 1e-4
end
subsection Output
  set Directory      = non_finite_results
  set Overwrite      = true
  set Progress       = false
  set Timer summary  = false
  set Probe interval = 1e-4
  set Probes         = top = 0.1, 1.95
end
)";

  std::string
  write_prm(const std::string &name, const std::string &initial)
  {
    std::string text = body;
    text.replace(text.find("INITIAL"), 7, initial);
    std::ofstream(name) << text;
    return name;
  }

  bool
  contains(const std::string &s, const std::string &what)
  {
    return s.find(what) != std::string::npos;
  }
} // namespace

int
main()
{
  const std::string frost = FROST_EXECUTABLE;
  namespace fs            = std::filesystem;

  fs::remove_all("non_finite_results");
  const auto r = frost_tests::run_command(frost + " " + write_prm("nan_top.prm", "0"));
  // The stop message alone (the start-up lines carry no numbers that matter here).
  const auto at = r.output.find("frost: stopped");
  std::cout << (at == std::string::npos ? r.output : r.output.substr(at));
  frost_tests::check(r.status == 4, "NaN boundary temperature: exit status 4");
  frost_tests::check(contains(r.output, "material point") &&
                         contains(r.output, "temperature = NaN") &&
                         contains(r.output, "t = 0.0006 s (step 6)"),
                     "the message names the field, the point and the time of the first "
                     "step whose state holds it");
  std::string probes;
  {
    std::ifstream in("non_finite_results/probes.csv");
    probes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  unsigned int lines = 0;
  for (const char ch : probes)
    lines += ch == '\n';
  frost_tests::check(!contains(probes, "nan") && !contains(probes, "inf"),
                     "the probes written are finite");
  frost_tests::check(lines == 7,
                     "probes up to the step before the stop: header, t = 0 and 5 steps (" +
                         std::to_string(lines) + " lines)");

  fs::remove_all("non_finite_results");
  const auto r0 = frost_tests::run_command(frost + " " + write_prm("inf_initial.prm", "1/0"));
  std::cout << r0.output;
  frost_tests::check(r0.status == 1, "infinite initial temperature: exit status 1");
  frost_tests::check(contains(r0.output, "The initial state is not finite: material point") &&
                         contains(r0.output, "temperature = inf"),
                     "the message names the initial field");
  frost_tests::check(!fs::exists("non_finite_results"), "no output written");
  return frost_tests::finish();
}
