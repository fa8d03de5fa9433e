// Checkpoint and restart of an adapted grid: examples/adaptive_front/adaptive.prm (the quickstart's
// freeze-thaw scene on 0.5 m cells refined to 0.25 m at the front and next to the source) to
// t = 0.06 s, adapting every 20 steps, with a checkpoint at step 70. Checked:
// - the checkpoint holds the forest (the triangulation's own save(), the points attached to its
//   cells), listed with checksums in files.bin;
// - the run restarted from it adapts on (steps 80, 100, 120) and writes bitwise the probes.csv of
//   the uninterrupted run, and its report of the adaptations is the same; so it does with
//   'Grid/Rank-independent results = false', where the sums depend on the partition;
// - the hash of probes.csv is printed: it is the same on one and two ranks (mpirun=1, mpirun=2);
// - a corrupted and a truncated forest file, and a checkpoint without its list of files, are
//   refused with a message naming the file and the reason, before anything is written.
#include <frost/base/input_error.h>
#include <frost/dem/state_file.h>
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <cstdio>
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <iostream>
#include <scene_runs.h>
#include <sstream>

namespace
{
  std::string
  scene_text(const std::string &directory,
             const std::string &checkpoint,
             const bool         rank_independent = true)
  {
    std::string text = frost_tests::read_file(std::string(FROST_SOURCE_DIR) +
                                              "/examples/adaptive_front/adaptive.prm");
    // 'set Scene' belongs to the executable.
    const auto scene = text.find("set Scene");
    text.erase(scene, text.find('\n', scene) + 1 - scene);
    return text +
           "subsection Simulation control\n  set End time = 0.06\nend\n"
           "subsection Grid\n  set Rank-independent results = " +
           std::string(rank_independent ? "true" : "false") +
           "\n  subsection Adaptive refinement\n    set Interval = 20\n  end\nend\n"
           "subsection Output\n  set Directory = " +
           directory +
           "\n  set Output interval = 0\n  set Snapshot times =\n  set Progress = false\n"
           "  set Timer summary = false\nend\n"
           "subsection Checkpoint\n" +
           checkpoint + "end\n";
  }

  /// Runs the scene of @p text; returns its report's line on the adaptive refinement.
  std::string
  run(const std::string &text, MPI_Comm comm)
  {
    return frost_tests::line_starting(frost_tests::run_scene(text, comm), "Adaptive refinement: ");
  }
} // namespace


int
main(int argc, char **argv)
{
  namespace fs = std::filesystem;
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           world = MPI_COMM_WORLD;
  const unsigned int                       rank  = dealii::Utilities::MPI::this_mpi_process(world);

  if (rank == 0)
    for (const char *dir : {"whole",
                            "saved",
                            "restarted",
                            "whole-ranks",
                            "saved-ranks",
                            "restarted-ranks",
                            "corrupted",
                            "truncated",
                            "unlisted",
                            "bad"})
      fs::remove_all(dir);
  MPI_Barrier(world);

  const std::string whole = run(scene_text("whole", "  set Interval = 70\n"), world);
  if (rank == 0)
  {
    fs::rename("whole/checkpoint", "saved");
    frost_tests::check(fs::exists("saved/files.bin") && fs::exists("saved/forest") &&
                           fs::exists("saved/forest.info"),
                       "the checkpoint holds the forest (forest, forest.info) and files.bin");
    fs::create_directories("restarted");
  }
  MPI_Barrier(world);
  const std::string restarted = run(scene_text("restarted", "  set Restart from = saved\n"), world);

  if (rank == 0)
  {
    const std::string probes = frost_tests::read_file("whole/probes.csv");
    frost_tests::check(!probes.empty() && frost_tests::read_file("restarted/probes.csv") == probes,
                       "the restarted run writes bitwise the probes.csv of the uninterrupted one");
    unsigned int n = 0;
    std::sscanf(whole.c_str(), "Adaptive refinement: %u adaptations", &n);
    frost_tests::check(n >= 4 && restarted == whole,
                       "the restarted run reports the same adaptations (" + whole + ")");
    std::printf("probes.csv: %zu bytes, FNV-1a %016llx\n",
                probes.size(),
                static_cast<unsigned long long>(frost::dem::fnv1a(probes.data(), probes.size())));
  }
  MPI_Barrier(world);

  // Summed in the ranks' order, the results depend on the partition: the restart is bitwise only
  // on the partition of the uninterrupted run after its checkpoint.
  run(scene_text("whole-ranks", "  set Interval = 70\n", false), world);
  if (rank == 0)
  {
    fs::rename("whole-ranks/checkpoint", "saved-ranks");
    fs::create_directories("restarted-ranks");
  }
  MPI_Barrier(world);
  run(scene_text("restarted-ranks", "  set Restart from = saved-ranks\n", false), world);
  if (rank == 0)
  {
    const std::string probes = frost_tests::read_file("whole-ranks/probes.csv");
    frost_tests::check(!probes.empty() &&
                           frost_tests::read_file("restarted-ranks/probes.csv") == probes,
                       "with 'Rank-independent results = false' too");

    // Bad forests.
    fs::copy("saved", "corrupted");
    frost_tests::flip_byte("corrupted/forest", fs::file_size("corrupted/forest") - 20);
    fs::copy("saved", "truncated");
    std::string data;
    for (const auto &entry : fs::directory_iterator("truncated"))
      if (entry.path().filename().string().rfind("forest_", 0) == 0)
        data = entry.path().filename().string();
    frost_tests::check(!data.empty(), "the points are attached to the forest (forest_*.data)");
    if (!data.empty())
      fs::resize_file("truncated/" + data, fs::file_size("truncated/" + data) / 2);
    fs::copy("saved", "unlisted");
    fs::remove("unlisted/files.bin");
  }
  MPI_Barrier(world);
  frost_tests::expect_scene_refused(scene_text("bad", "  set Restart from = corrupted\n"),
                                    "forest' is corrupted (checksum mismatch)",
                                    "a corrupted forest",
                                    world);
  frost_tests::expect_scene_refused(scene_text("bad", "  set Restart from = truncated\n"),
                                    ".data' is truncated or has trailing data",
                                    "a truncated forest",
                                    world);
  frost_tests::expect_scene_refused(scene_text("bad", "  set Restart from = unlisted\n"),
                                    "files.bin' is missing",
                                    "a checkpoint without files.bin",
                                    world);
  if (rank == 0)
    frost_tests::check(!fs::exists("bad"), "a refused restart writes nothing");
  return rank == 0 ? frost_tests::finish() : 0;
}
