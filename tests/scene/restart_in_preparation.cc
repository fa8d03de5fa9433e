// A restart from a checkpoint written in the preparation stage (t < 0) continues bitwise: its
// probes follow the points chosen at the start of the uninterrupted run. Found by
// contrib/faults/full_disk.py: the restarted run chose the probes' points again at t = 0, and
// the column had settled by then. Here a probe lies just below half-way between two points of a
// column that settles under its load in the preparation stage (dry, so that it settles at
// once): at the start the lower point is nearer, at t = 0 the upper one.
#include <frost/dem/state_file.h>
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <cstdio>
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <iostream>
#include <scene_runs.h>

namespace
{
  std::string
  scene(const std::string &directory, const double end, const std::string &checkpoint)
  {
    char control[200];
    std::snprintf(control,
                  sizeof(control),
                  "subsection Simulation control\n  set Start time = -0.01\n  set End time = %g\n"
                  "  set Time step = 5e-4\nend\n",
                  end);
    return std::string(control) +
           "subsection Grid\n  set Upper corner = 0.5, 2\n  set Cells = 1, 4\nend\n"
           "subsection Material points\n  set Points per cell direction = 2\nend\n"
           "subsection Mechanics\n  set Enabled = true\n"
           "  set Solid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0\n"
           "  set Traction = top: 0, -100e3\nend\n"

           "subsection Heat transfer\n  set Enabled = true\n"
           "  set Fixed temperature = top: 5 * (t > 0)\nend\n"
           "subsection Checkpoint\n" +
           checkpoint +
           "end\n"
           "subsection Output\n  set Directory = " +
           directory +
           "\n  set Output interval = 0\n  set Probe interval = 1e-3\n"
           "  set Probes = P = 0.125, 1.249\n  set Progress = false\n  set Timer summary = false\n"
           "end\n";
  }
} // namespace


int
main(int argc, char **argv)
{
  namespace fs = std::filesystem;
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           world = MPI_COMM_WORLD;
  for (const char *d : {"whole", "stage", "saved", "restarted"})
    fs::remove_all(d);

  // Checkpoints every 6 steps: the uninterrupted run writes them at t = -0.007, -0.004, -0.001,
  // 0.002, 0.005 and 0.008 s; the stage alone (ending at t = 0) only the first three, the last
  // of which the restart starts from.
  frost_tests::run_scene(scene("whole", 0.01, "  set Interval = 6\n"), world);
  frost_tests::run_scene(scene("stage", 0, "  set Interval = 6\n"), world);
  fs::rename("stage/checkpoint", "saved");
  fs::create_directories("restarted");
  const std::string log = frost_tests::run_scene(
      scene("restarted", 0.01, "  set Interval = 6\n  set Restart from = saved\n"),
      world);
  std::cout << frost_tests::line_starting(log, "Restarted") << "\n";

  const std::string whole = frost_tests::read_file("whole/probes.csv");
  frost_tests::check(!whole.empty() && frost_tests::read_file("restarted/probes.csv") == whole,
                     "the run restarted at t < 0 writes bitwise the probes.csv of the "
                     "uninterrupted one");
  std::printf("probes.csv: %zu bytes, FNV-1a %016llx\n",
              whole.size(),
              static_cast<unsigned long long>(frost::dem::fnv1a(whole.data(), whole.size())));
  return 0;
}
