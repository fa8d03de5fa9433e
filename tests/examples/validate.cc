// Every parameter file under examples/ is accepted by 'frost --validate', run where its README
// runs it, so that relative includes and paths resolve as they do there: from its own folder,
// except rve_biaxial's, which run from a directory holding the packing that prepare.prm saves
// (prepared here with 60 grains). The list is printed, so a new, renamed or removed example
// changes the output and must be acknowledged here. --validate builds the scene's parameters
// (every expression, every cross-check, the packing file read and checked) and writes nothing.
#include <algorithm>
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <string>
#include <vector>

int
main()
{
  namespace fs                      = std::filesystem;
  const fs::path           examples = fs::path(FROST_SOURCE_DIR) / "examples";
  std::vector<std::string> files;
  for (const auto &entry : fs::recursive_directory_iterator(examples))
    if (entry.is_regular_file() && entry.path().extension() == ".prm" &&
        entry.path().string().find("/output") == std::string::npos)
      files.push_back(fs::relative(entry.path(), examples).string());
  std::sort(files.begin(), files.end());
  frost_tests::check(!files.empty(), "examples/ holds parameter files");

  // rve_biaxial/README.md: prepare.prm saves output_rve_biaxial/packing/packing.state, which the
  // biaxial files read, relative to where both run.
  const std::string biaxial = (fs::current_path() / "biaxial").string();
  fs::create_directories(biaxial);
  std::ofstream(biaxial + "/prepare.prm")
      << "include " << (examples / "rve_biaxial" / "prepare.prm").string() << "\n"
      << "subsection DEM RVE\n  subsection Packing\n    set Number of grains = 60\n  end\nend\n"
      << "subsection RVE laboratory\n  set Snapshots = false\nend\n"
      << "subsection Output\n  set Overwrite = true\n  set Progress = false\n"
      << "  set Timer summary = false\nend\n";
  const auto prepared =
      frost_tests::run_command("cd '" + biaxial + "' && " + FROST_EXECUTABLE + " prepare.prm");
  frost_tests::check(prepared.status == 0, "the biaxial tests' packing is prepared");

  for (const auto &file : files)
  {
    const fs::path    path = examples / file;
    const std::string where =
        file.rfind("rve_biaxial/", 0) == 0 ? biaxial : path.parent_path().string();
    const auto r  = frost_tests::run_command("cd '" + where + "' && " + FROST_EXECUTABLE +
                                            " --validate '" + path.string() + "'");
    const bool ok = r.status == 0 && r.output.find(": valid") != std::string::npos;
    frost_tests::check(ok, file + (ok ? "" : ": " + r.output));
  }
  return frost_tests::finish();
}
