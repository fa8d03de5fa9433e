// doc/parameters.md is the output of 'frost --print-parameters markdown': fails when it is stale.
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <sstream>

int
main()
{
  const auto generated =
      frost_tests::run_command(std::string(FROST_EXECUTABLE) + " --print-parameters markdown");
  std::ifstream      file(std::string(FROST_SOURCE_DIR) + "/doc/parameters.md");
  std::ostringstream doc;
  doc << file.rdbuf();
  frost_tests::check(generated.status == 0, "frost --print-parameters markdown runs");
  frost_tests::check(generated.output == doc.str(),
                     "doc/parameters.md is up to date (else run "
                     "contrib/utilities/update_parameter_doc)");

  // The prm form is itself a valid parameter file.
  const auto prm = frost_tests::run_command(std::string(FROST_EXECUTABLE) +
                                            " --print-parameters > defaults.prm");
  const auto valid =
      frost_tests::run_command(std::string(FROST_EXECUTABLE) + " --validate defaults.prm");
  frost_tests::check(prm.status == 0 && valid.status == 0,
                     "the --print-parameters output validates as a parameter file");
  return frost_tests::finish();
}
