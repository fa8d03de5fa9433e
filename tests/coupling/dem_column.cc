// The MPM-DEM column (paper Sec. 6.1, case 1 shortened to t = 0.1 s, the calibrated 400-grain RVEs
// of doc/dem.md, one DEM step per MPM step), and the distributed RVE pool:
// - pore pressure at the probes within 5% of the load scale of the analytical solution
//   (Eqs. 58-60) from t = 0.032 s on, and the surface settlement within 5%;
// - RVEs distributed over all ranks, with their points migrating between ranks every step, return
//   bitwise the stresses of the same RVEs on one rank;
// - a run restarted from its checkpoint at step 5200 writes bitwise the same probes.csv and
//   rves.csv as the uninterrupted run;
// - the checkpoint is HDF5 (state.h5, the default format): a corrupted one, one with a truncated
//   header or state, a mismatched one and one whose state is a directory are refused with a
//   message that names the file and the reason, before anything is written.
#include <frost/base/input_error.h>
#include <frost/coupling/rve_pool.h>
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <frost_tests.h>
#include <fstream>
#include <iostream>
#include <scene_runs.h>
#include <sstream>

#include "consolidation_tools.h"
#include "dem_test_tools.h"

namespace
{
  const double q_s = 10e3;

  std::string
  scene_text(const std::string &directory, const std::string &checkpoint, const int cells = 50)
  {
    std::string text = consolidation::column(
        directory,
        q_s,
        0,
        0.1,
        1e-4,
        "",
        "subsection Simulation control\n  set Start time = -0.5\nend\n"
        "subsection Material\n  set Effective stress model = DEM RVE\nend\n"
        "subsection DEM RVE\n  subsection Packing\n    set Number of grains = 400\n  end\nend\n"
        "subsection Output\n  set Output interval = 0\n  set Probe interval = 1e-3\nend\n"
        "subsection Hydraulics\n  set Solver tolerance = 1e-12\nend\n"
        "subsection Checkpoint\n" +
            checkpoint + "end\n");
    text.erase(0, text.find('\n') + 1); // 'set Scene' belongs to the executable
    // The surcharge balances the RVEs' 100 kPa during the stage; q_s comes on at t = 0.
    const std::string load = "top: 0, -110000";
    text.replace(text.find(load), load.size(), "top: 0, -100e3 - 10e3 * (t >= 0)");
    if (cells != 50)
    {
      const auto at = text.find("set Cells = 1, 50");
      text.replace(at, 17, "set Cells = 1, " + std::to_string(cells));
    }
    return text;
  }

  /// Stresses of eight points after five increments through a pool on @p comm. On several ranks
  /// point k lives on rank (k + step) % ranks: every point migrates every step.
  std::vector<double>
  pool_stresses(const frost::dem::RveState &packing, MPI_Comm comm)
  {
    using namespace frost;
    coupling::RvePool   pool({packing}, {1, 0}, 1.5e-5, 23.53e6, comm);
    const unsigned int  rank = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int  n    = dealii::Utilities::MPI::n_mpi_processes(comm);
    std::vector<double> all(8 * 3, 0.0);
    for (unsigned int step = 0; step < 5; ++step)
    {
      std::vector<unsigned long long>            ids;
      std::vector<physics::StressIncrement<2>>   increments;
      std::vector<dealii::SymmetricTensor<2, 2>> stresses;
      for (unsigned long long k = 0; k < 8; ++k)
        if ((k + step) % n == rank)
        {
          ids.push_back(k);
          physics::StressIncrement<2> inc;
          inc.velocity_gradient_increment[0][0] = -1e-5 * (k + 1);
          inc.velocity_gradient_increment[0][1] = 2e-5 * step;
          inc.velocity_gradient_increment[1][1] = 1e-5 * k;
          inc.temperature_increment             = 0.1 * k;
          increments.push_back(inc);
          stresses.emplace_back();
        }
      pool.update_stresses(ids, increments, stresses);
      std::fill(all.begin(), all.end(), 0.0);
      for (std::size_t p = 0; p < ids.size(); ++p)
        for (unsigned int c = 0; c < 3; ++c)
          all[3 * ids[p] + c] = stresses[p].access_raw_entry(c);
      for (double &v : all)
        v = dealii::Utilities::MPI::sum(v, comm); // one non-zero term per entry: exact
    }
    return all;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           world = MPI_COMM_WORLD;
  const unsigned int                       rank  = dealii::Utilities::MPI::this_mpi_process(world);
  const unsigned int                       ranks = dealii::Utilities::MPI::n_mpi_processes(world);

  if (rank == 0)
    for (const char *dir : {"saved", "corrupted", "truncated", "cut", "hollow", "bad", "restarted"})
      std::filesystem::remove_all(dir);
  MPI_Barrier(world);
  {
    const auto packing     = dem_test::compacted_packing(60, 4);
    const auto distributed = pool_stresses(packing, world);
    if (rank == 0)
      frost_tests::check(distributed == pool_stresses(packing, MPI_COMM_SELF) &&
                             distributed[0] != distributed[3],
                         "RVEs on " + std::to_string(ranks) +
                             " ranks, their points migrating every step, return bitwise the "
                             "stresses of one rank");
  }
  frost_tests::run_scene(scene_text("parallel", "  set Interval = 5200\n"), world);
  if (rank == 0)
    std::filesystem::rename("parallel/checkpoint", "saved");
  MPI_Barrier(world);

  // Restart from step 5200 (t = 0.02 s) into another directory with the saved records.
  if (rank == 0)
  {
    std::filesystem::remove_all("restarted");
    std::filesystem::create_directories("restarted");
  }
  MPI_Barrier(world);
  frost_tests::run_scene(scene_text("restarted", "  set Restart from = saved\n"), world);

  if (rank == 0)
  {
    frost_tests::check(frost_tests::read_file("restarted/probes.csv") ==
                               frost_tests::read_file("parallel/probes.csv") &&
                           frost_tests::read_file("restarted/rves.csv") ==
                               frost_tests::read_file("parallel/rves.csv") &&
                           !frost_tests::read_file("parallel/rves.csv").empty(),
                       "the restarted run writes bitwise the probes and RVE records of the "
                       "uninterrupted one");

    auto serial = consolidation::read_csv("parallel/probes.csv");
    frost_tests::check(serial["time"].size() == 101, "the run recorded 101 probe rows");
    // Against Eqs. 58-60 from t = 0.032 s on.
    double e_p = 0, e_u = 0, u_scale = 0;
    for (std::size_t k = 0; k < serial["time"].size(); ++k)
    {
      const double t = serial["time"][k];
      if (t < 0.032 - 1e-9)
        continue;
      e_p = std::max(e_p, std::abs(serial["z04:p"][k] - consolidation::solution(q_s, 0, t, 0.4).p));
      e_p = std::max(e_p, std::abs(serial["z10:p"][k] - consolidation::solution(q_s, 0, t, 1.0).p));
      const double u = consolidation::solution(q_s, 0, t, 0).u;
      e_u            = std::max(e_u, std::abs(serial["top:uy"][k] - u));
      u_scale        = std::max(u_scale, std::abs(u));
    }
    std::printf("largest pore-pressure error %.2f%% of q_s, settlement error %.2f%%\n",
                100 * e_p / q_s,
                100 * e_u / u_scale);
    frost_tests::check(e_p <= 0.05 * q_s,
                       "MPM-DEM pore pressure at both probes within 5% of q_s from t = 0.032 s");
    frost_tests::check(e_u <= 0.05 * u_scale, "MPM-DEM surface settlement within 5%");
  }
  MPI_Barrier(world);

  // Bad checkpoints.
  if (rank == 0)
  {
    // The checkpoint is HDF5 (the default format): state.h5 holds every rank's points and RVEs.
    std::filesystem::copy("saved", "corrupted");
    frost_tests::flip_byte("corrupted/state.h5",
                           std::filesystem::file_size("corrupted/state.h5") / 2);
    std::filesystem::copy("saved", "truncated");
    std::filesystem::resize_file("truncated/header.bin", 100);
    std::filesystem::copy("saved", "cut");
    std::filesystem::resize_file("cut/state.h5", std::filesystem::file_size("cut/state.h5") - 4096);
    // The state replaced by a directory.
    std::filesystem::copy("saved", "hollow");
    std::filesystem::remove("hollow/state.h5");
    std::filesystem::create_directory("hollow/state.h5");
  }
  MPI_Barrier(world);
  frost_tests::expect_scene_refused(scene_text("bad", "  set Restart from = corrupted\n"),
                                    "state.h5' is corrupted (checksum mismatch)",
                                    "a corrupted checkpoint",
                                    world);
  frost_tests::expect_scene_refused(scene_text("bad", "  set Restart from = truncated\n"),
                                    "header.bin' is truncated",
                                    "a truncated checkpoint",
                                    world);
  frost_tests::expect_scene_refused(scene_text("bad", "  set Restart from = cut\n"),
                                    "state.h5' is truncated or has trailing data",
                                    "a truncated state.h5",
                                    world);
  frost_tests::expect_scene_refused(scene_text("bad", "  set Restart from = hollow\n"),
                                    "state.h5' is missing or unreadable",
                                    "a checkpoint whose part is not a file",
                                    world);
  frost_tests::expect_scene_refused(
      scene_text("bad", "  set Restart from = saved\n", 25),
      "was written for another scene: it has 'Grid/Cells = 1, 50' where this file has "
      "'Grid/Cells = 1, 25'",
      "a checkpoint of another scene",
      world);
  frost_tests::expect_scene_refused(scene_text("bad", "  set Restart from = nowhere\n"),
                                    "it is not a directory",
                                    "a missing checkpoint",
                                    world);
  if (rank == 0)
    frost_tests::check(!std::filesystem::exists("bad"), "a refused restart writes nothing");
  return rank == 0 ? frost_tests::finish() : 0;
}
