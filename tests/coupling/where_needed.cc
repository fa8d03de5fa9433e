// The model 'DEM RVE where needed' in a scene (issue 18): the quickstart (examples/quickstart)
// reduced to one point per cell, 60-grain RVEs and 0.1 s of freezing, on two ranks:
// - with the region criterion true everywhere, every point has its RVE from the start and the run
//   is bitwise the 'DEM RVE' run: the same probes.csv and particle snapshot;
// - with the ice-saturation criterion (S_c > 0.01, neighbourhood 0.5 m) the scene is mixed: no
//   RVE at the start, some but not all points promoted by the end, the RVE count growing;
// - the mixed run gives byte-identical probes.csv and rves.csv on 2 ranks and on 1, and the same
//   lines in its snapshot (their order follows the point ids, which follow the partition);
// - the mixed run restarted from its checkpoint at step 200 (t = 0.05 s, with RVEs and continuum
//   points) writes byte-identical probes.csv, rves.csv and snapshot.
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <iostream>
#include <sstream>

#include "consolidation_tools.h"

namespace
{
  const std::string snapshot = "/particles_t=0.1.csv";

  void
  run(const std::string &directory, const std::string &text, MPI_Comm comm)
  {
    dealii::ParameterHandler prm;
    prm.declare_entry("Scene", "mpm");
    frost::Scene<2>::declare_parameters(prm);
    prm.parse_input(std::string(FROST_SOURCE_DIR) + "/examples/quickstart/quickstart.prm");
    prm.parse_input_from_string(
        "subsection Simulation control\n  set End time = 0.1\nend\n"
        "subsection Material points\n  set Points per cell direction = 1\nend\n"
        "subsection DEM RVE\n  subsection Packing\n    set Number of grains = 60\n  end\n"
        "  subsection Where needed\n    set Ice saturation = 0.01\n"
        "    set Neighbourhood distance = 0.5\n  end\nend\n"
        "subsection Output\n  set Directory = " +
        directory +
        "\n  set Output interval = 0\n  set Progress = false\n  set Timer summary = false\n"
        "  set Snapshot times = 0.1\nend\n" +
        text);
    std::ostringstream log;
    auto              *previous = std::cout.rdbuf(log.rdbuf());
    frost::Scene<2>(prm, comm).run();
    std::cout.rdbuf(previous);
  }

  /// The lines of @p file sorted (a snapshot is sorted by point id, and the ids of generated
  /// points follow the partition's cell numbering).
  std::vector<std::string>
  sorted_lines(const std::string &file)
  {
    std::ifstream            in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);)
      lines.push_back(line);
    std::sort(lines.begin(), lines.end());
    return lines;
  }

  bool
  same(const std::string &a, const std::string &b, const std::string &file)
  {
    const std::string x = frost_tests::read_file(a + file);
    return !x.empty() && x == frost_tests::read_file(b + file);
  }

  const std::string where_needed =
      "subsection Material\n  set Effective stress model = DEM RVE where needed\nend\n";
  const std::string criteria      = "subsection DEM RVE\n  subsection Where needed\n"
                                    "    set Criteria = ice saturation\n  end\nend\n";
  const std::string everywhere    = "subsection DEM RVE\n  subsection Where needed\n"
                                    "    set Criteria = ice saturation, region\n"
                                    "    set Region = 1\n  end\nend\n";
  const std::string no_checkpoint = "subsection Checkpoint\n  set Interval = 0\nend\n";
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           world = MPI_COMM_WORLD;
  const bool root = dealii::Utilities::MPI::this_mpi_process(world) == 0;
  AssertThrow(dealii::Utilities::MPI::n_mpi_processes(world) == 2,
              dealii::ExcMessage("run on two ranks"));
  if (root)
    for (const char *dir : {"all_dem", "all_where", "mixed", "mixed_one", "restarted", "saved"})
      std::filesystem::remove_all(dir);
  MPI_Barrier(world);

  run("all_dem", no_checkpoint, world);
  run("all_where", where_needed + everywhere + no_checkpoint, world);
  run("mixed",
      where_needed + criteria + "subsection Checkpoint\n  set Interval = 200\nend\n",
      world);
  if (root)
  {
    // The same checkpoint schedule: a checkpoint rebuilds the AMG hierarchy, as a restart does.
    run("mixed_one",
        where_needed + criteria + "subsection Checkpoint\n  set Interval = 200\nend\n",
        MPI_COMM_SELF);
    std::filesystem::rename("mixed/checkpoint", "saved");
    std::filesystem::create_directories("restarted");
  }
  MPI_Barrier(world);
  run("restarted",
      where_needed + criteria + "subsection Checkpoint\n  set Restart from = saved\nend\n",
      world);
  if (!root)
    return 0;

  frost_tests::check(same("all_dem", "all_where", "/probes.csv") &&
                         same("all_dem", "all_where", snapshot),
                     "promoted everywhere from the start: probes.csv and the snapshot are bitwise "
                     "those of 'DEM RVE'");
  auto              rves    = consolidation::read_csv("mixed/rves.csv");
  const std::size_t last    = rves["rves"].size() - 1;
  bool              growing = true;
  for (std::size_t k = 1; k <= last; ++k)
    growing = growing && rves["rves"][k] >= rves["rves"][k - 1];
  frost_tests::check(rves["rves"][0] == 0 && rves["rves"][last] > 0 &&
                         rves["rves"][last] < rves["points"][last] && growing,
                     "mixed: no RVE at the start, some but not all points promoted by t = 0.1 s, "
                     "the count never falling");
  frost_tests::check(same("mixed", "mixed_one", "/probes.csv") &&
                         same("mixed", "mixed_one", "/rves.csv") &&
                         sorted_lines("mixed" + snapshot).size() > 200 &&
                         sorted_lines("mixed" + snapshot) == sorted_lines("mixed_one" + snapshot),
                     "mixed: probes.csv and rves.csv of 2 ranks and 1 rank are byte-identical, "
                     "and so are the lines of the snapshot");
  frost_tests::check(same("mixed", "restarted", "/probes.csv") &&
                         same("mixed", "restarted", "/rves.csv") &&
                         same("mixed", "restarted", snapshot),
                     "mixed: the run restarted at step 200 writes byte-identical probes.csv, "
                     "rves.csv and snapshot");
  frost_tests::check(!same("mixed", "all_dem", "/probes.csv"),
                     "the mixed run differs from the all-DEM run (the comparisons can tell)");
  return frost_tests::finish();
}
