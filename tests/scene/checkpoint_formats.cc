// The two checkpoint formats (doc/checkpoints.md) on a heated, loaded, drained column (the
// thermo-consolidation of doc/mpm.md, shortened), on one rank and on two:
// - the format does not change the run, and a restart from either continues bitwise: the HDF5
//   checkpoint, and the binary one, the format before HDF5 (which a restart still reads);
// - state.h5 holds every point with every property, read back with Frost's HDF5 reader as
//   h5py would: the grains' volume sum (1 - n) V of its points is that of the run's start, and
//   the temperatures lie between the initial 0 C and the heated top's 10 C;
// - a truncated or corrupted state.h5, a corrupted or missing rank file of the last rank (which
//   on two ranks rank 0 does not read), a binary checkpoint of an older format version and a
//   restart with another field-output format are refused with one message, writing nothing.
#include <frost/io/hdf5_file.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <frost_tests.h>
#include <fstream>
#include <functional>
#include <iostream>
#include <scene_runs.h>

#include "consolidation_tools.h"

namespace
{
  std::string
  scene(const std::string &directory, const std::string &checkpoint, const std::string &output = "")
  {
    return frost_tests::without_scene_line(
        consolidation::column(directory,
                              10e3,
                              10,
                              0.01,
                              1e-4,
                              "",
                              "subsection Output\n  set Probe interval = 0\n" + output +
                                  "end\nsubsection Checkpoint\n" + checkpoint + "end\n"));
  }
} // namespace


int
main(int argc, char **argv)
{
  namespace fs = std::filesystem;
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           world = MPI_COMM_WORLD;
  const bool         root    = dealii::Utilities::MPI::this_mpi_process(world) == 0;
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(world);
  // The files are handled by rank 0 alone, the others wait for it.
  const auto on_root = [&](const std::function<void()> &f)
  {
    if (root)
      f();
    MPI_Barrier(world);
  };
  on_root(
      [&]
      {
        for (const char *d : {"whole_h5",
                              "whole_bin",
                              "saved_h5",
                              "saved_bin",
                              "from_h5",
                              "from_bin",
                              "truncated",
                              "corrupted",
                              "old_version",
                              "rank_corrupted",
                              "rank_missing",
                              "bad"})
          fs::remove_all(d);
      });

  char last_rank[32];
  std::snprintf(last_rank, sizeof(last_rank), "rank-%04u.bin", n_ranks - 1);
  const std::string last_rank_file = last_rank;

  const std::string grain_volume_0 = frost_tests::line_starting(
      frost_tests::run_scene(scene("whole_h5", "  set Interval = 50\n"), world),
      "Grain mass");
  on_root([&] { fs::rename("whole_h5/checkpoint", "saved_h5"); });
  frost_tests::run_scene(scene("whole_bin", "  set Interval = 50\n  set Format = binary\n"), world);
  on_root([&] { fs::rename("whole_bin/checkpoint", "saved_bin"); });
  if (root)
    frost_tests::check(fs::exists("saved_h5/state.h5") && !fs::exists("saved_h5/rank-0000.bin") &&
                           fs::exists("saved_bin/rank-0000.bin") &&
                           !fs::exists("saved_bin/state.h5"),
                       "Format = hdf5 writes state.h5, Format = binary the rank files");
  if (root)
    frost_tests::check(frost_tests::read_file("whole_h5/probes.csv") ==
                           frost_tests::read_file("whole_bin/probes.csv"),
                       "the checkpoint format does not change the run");

  frost_tests::run_scene(scene("from_h5", "  set Restart from = saved_h5\n"), world);
  frost_tests::run_scene(scene("from_bin", "  set Restart from = saved_bin\n"), world);
  if (root)
  {
    frost_tests::check(frost_tests::read_file("from_h5/probes.csv") ==
                               frost_tests::read_file("whole_h5/probes.csv") &&
                           frost_tests::read_file("whole_h5/probes.csv").size() > 1000,
                       "a restart from the HDF5 checkpoint writes bitwise the probes of the "
                       "uninterrupted run");
    frost_tests::check(frost_tests::read_file("from_bin/probes.csv") ==
                           frost_tests::read_file("whole_h5/probes.csv"),
                       "a restart from the binary checkpoint (the format before HDF5) too");
  }

  // What state.h5 holds, read back by the ranks that wrote it, each its own rows.
  {
    using dealii::Utilities::MPI::max;
    using dealii::Utilities::MPI::min;
    using dealii::Utilities::MPI::sum;
    frost::hdf5::File file("saved_h5/state.h5", frost::hdf5::File::Mode::read_only, world);
    const auto        volume   = file.read<double>("points/volume");
    const auto        porosity = file.read<double>("points/porosity");
    const auto        T        = file.read<double>("points/T");
    const auto        stress   = file.read<double>("points/effective_stress", 3);
    double            grains   = 0;
    for (std::size_t k = 0; k < volume.size(); ++k)
      grains += (1 - porosity[k]) * volume[k];
    grains                  = sum(grains, world);
    const std::size_t n     = sum(volume.size(), world);
    const std::size_t n_s   = sum(stress.size(), world);
    const double      T_min = min(T.empty() ? 1e300 : *std::min_element(T.begin(), T.end()), world);
    const double T_max     = max(T.empty() ? -1e300 : *std::max_element(T.begin(), T.end()), world);
    const std::string unit = file.string_attribute("points/T", "unit");
    const std::string parameters = file.string_attribute("", "parameters");
    if (root)
    {
      std::cout << "state.h5: format '" << file.string_attribute("", "format") << "', step "
                << file.uint_attribute("", "step") << ", t = " << file.double_attribute("", "time")
                << " s, " << n << " points" << std::endl;
      // The run's report: "Grain mass: START kg at the start, ...", the sum of (1 - n) V.
      const double start = std::stod(grain_volume_0.substr(grain_volume_0.find(':') + 1));
      frost_tests::check_close("grain volume sum of state.h5's points (m^3/m)",
                               grains,
                               start,
                               1e-12);
      frost_tests::check(n == 200 && n_s == 3 * 200 && T_min >= 0 && T_max <= 10 && T_max > 1,
                         "state.h5 holds the 200 points, their temperatures within [0, 10] C");
      frost_tests::check(unit == "C" && parameters.find("Grid/Cells = 1, 50") != std::string::npos,
                         "the datasets carry their units, the file the entries of its scene");
    }
  }

  on_root(
      [&]
      {
        fs::copy("saved_h5", "truncated");
        fs::resize_file("truncated/state.h5", fs::file_size("truncated/state.h5") / 2);
        fs::copy("saved_h5", "corrupted");
        frost_tests::flip_byte("corrupted/state.h5", fs::file_size("corrupted/state.h5") / 2);
        fs::copy("saved_bin", "rank_corrupted");
        frost_tests::flip_byte("rank_corrupted/" + last_rank_file,
                               fs::file_size("rank_corrupted/" + last_rank_file) / 2);
        fs::copy("saved_bin", "rank_missing");
        fs::remove("rank_missing/" + last_rank_file);
        // A binary checkpoint of an older Frost: the version field follows the 8-byte signature.
        fs::copy("saved_bin", "old_version");
        std::fstream f("old_version/header.bin", std::ios::in | std::ios::out | std::ios::binary);
        const std::uint32_t two = 2;
        f.seekp(8);
        f.write(reinterpret_cast<const char *>(&two), sizeof(two));
      });
  frost_tests::expect_scene_refused(scene("bad", "  set Restart from = truncated\n"),
                                    "state.h5' is truncated or has trailing data",
                                    "a truncated state.h5",
                                    world);
  frost_tests::expect_scene_refused(scene("bad", "  set Restart from = corrupted\n"),
                                    "state.h5' is corrupted (checksum mismatch)",
                                    "a corrupted state.h5",
                                    world);
  frost_tests::expect_scene_refused(scene("bad", "  set Restart from = rank_corrupted\n"),
                                    last_rank_file + "' is corrupted (checksum mismatch)",
                                    "a corrupted rank file of the last rank",
                                    world);
  frost_tests::expect_scene_refused(scene("bad", "  set Restart from = rank_missing\n"),
                                    last_rank_file + "' is missing or unreadable",
                                    "a missing rank file of the last rank",
                                    world);
  frost_tests::expect_scene_refused(scene("bad", "  set Restart from = old_version\n"),
                                    "has checkpoint format version 2; this Frost reads version 3",
                                    "a checkpoint of an older format version",
                                    world);
  frost_tests::expect_scene_refused(
      scene("bad", "  set Restart from = saved_h5\n", "  set Format = hdf5\n"),
      "wrote its fields with 'Output/Format = vtu'",
      "a restart with another field-output format",
      world);
  if (root)
    frost_tests::check(!fs::exists("bad"), "a refused restart writes nothing");
  return frost_tests::finish();
}
