// DEM RVEs on an adaptive grid (issue 19): the adaptive quickstart scene (examples/adaptive_front)
// shrunk to 3 m x 5 m, every point with a 40-grain RVE, refined at the front every 20 steps to
// t = 0.04 s, with merging on. Checked:
// - the grid adapts during the run and splits points; every point then has exactly one RVE (the
//   RVE count of rves.csv is the report's point count: no child without one, no RVE left over);
// - a split point continues from a copy of its parent's RVE, made at the split: after the
//   adaptation at step 40 (t = 0.02 s, the first that splits points) rves.csv counts every point,
//   and in the next step the median child moves by less than half its parent's distance from the
//   packing's stress (an RVE made anew from the packing would move by about all of it);
// - the run restarted from its checkpoint at step 50 (forest, points and RVEs) writes bitwise
//   the probes.csv and rves.csv of the uninterrupted run;
// - the hashes of probes.csv and rves.csv are printed: the same on one and two ranks.
#include <frost/dem/state_file.h>
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <iostream>
#include <scene_runs.h>
#include <sstream>
#include <vector>

namespace
{
  std::string
  scene_text(const std::string &directory, const std::string &checkpoint)
  {
    return frost_tests::example_scene("adaptive_front/adaptive.prm") +
           "subsection Simulation control\n  set End time = 0.04\nend\n"
           "subsection Grid\n  set Upper corner = 3, 5\n  set Cells = 6, 10\n"
           "  subsection Adaptive refinement\n    set Interval = 20\n"
           "    set Region = x < 0.5 & y > 1 & y < 4.5\n    set Merge points = true\n  end\n"
           "end\n"
           "subsection Material points\n  set Region = y < 4.5\nend\n"
           "subsection Hydraulics\n  set Pore pressure = where(y > 4.5 - 1e-9): 0\nend\n"
           "subsection Heat transfer\n"
           "  set Fixed temperature = segment(0, 1, 0, 4.5): -5 * sin(2 * pi * t)\nend\n"
           "subsection Material\n  set Effective stress model = DEM RVE\nend\n"
           "subsection DEM RVE\n  subsection Contact\n"
           "    set Young's modulus = 6e8\n    set Additional frozen modulus = 3e9\n"
           "    set Phi shape = 2\n    set Normal bond strength = 2e5\n"
           "    set Tangential bond strength = 2e5\n"
           "    set Additional normal bond strength = 50e6\n"
           "    set Additional tangential bond strength = 50e6\n"
           "    set Ice volume in the grains = 0.083\n  end\n"
           "  subsection Packing\n    set Number of grains = 40\n  end\nend\n"
           "subsection Output\n  set Directory = " +
           directory +
           "\n  set Output interval = 0\n  set Snapshot times = 0, 0.0195, 0.02, 0.0205\n"
           "  set Probes = M0 = 0, 3; M1 = 1, 3; S0 = 0, 4.5; S1 = 1, 4.5\n"
           "  set Progress = false\n  set Timer summary = false\nend\n"
           "subsection Checkpoint\n" +
           checkpoint + "end\n";
  }

  /// Runs the scene of @p text; returns its report's line on the adaptive refinement.
  std::string
  run(const std::string &text, MPI_Comm comm)
  {
    return frost_tests::line_starting(frost_tests::run_scene(text, comm), "Adaptive refinement: ");
  }


  /// The stresses (sxx, syy, sxy) of a particle snapshot, one row per point in id order.
  std::vector<std::array<double, 3>>
  stresses(const std::string &file)
  {
    std::ifstream                      in(file);
    std::string                        line;
    std::vector<std::array<double, 3>> rows;
    std::getline(in, line);
    while (std::getline(in, line))
    {
      std::vector<double> v;
      std::stringstream   s(line);
      for (std::string cell; std::getline(s, cell, ',');)
        v.push_back(std::stod(cell));
      if (v.size() >= 10)
        rows.push_back({{v[7], v[8], v[9]}});
    }
    return rows;
  }

  double
  distance(const std::array<double, 3> &a, const std::array<double, 3> &b)
  {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     2 * (a[2] - b[2]) * (a[2] - b[2]));
  }

  /// The RVE count (second column) of rves.csv at time @p time ("": its last row).
  unsigned long long
  rve_count(const std::string &file, const std::string &time = "")
  {
    std::ifstream in(file);
    std::string   line, found;
    while (std::getline(in, line))
      if (!line.empty() && (time.empty() || line.rfind(time + ",", 0) == 0))
        found = line;
    const auto comma = found.find(',');
    return comma == std::string::npos ? 0 : std::stoull(found.substr(comma + 1));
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
    for (const char *dir : {"whole", "saved", "restarted"})
      fs::remove_all(dir);
  MPI_Barrier(world);

  const std::string whole = run(scene_text("whole", "  set Interval = 50\n"), world);
  if (rank == 0)
  {
    fs::rename("whole/checkpoint", "saved");
    fs::create_directories("restarted");
  }
  MPI_Barrier(world);
  const std::string restarted = run(scene_text("restarted", "  set Restart from = saved\n"), world);

  if (rank == 0)
  {
    unsigned int       n_adaptations = 0;
    unsigned long long cells = 0, most_cells = 0, n_points = 0, most_points = 0;
    unsigned int       level = 0;
    std::sscanf(whole.c_str(),
                "Adaptive refinement: %u adaptations; now %llu cells (at most %llu) to level %u, "
                "%llu points (at most %llu)",
                &n_adaptations,
                &cells,
                &most_cells,
                &level,
                &n_points,
                &most_points);
    const auto before = stresses("whole/particles_t=0.0195.csv");
    const auto at     = stresses("whole/particles_t=0.02.csv");
    const auto after  = stresses("whole/particles_t=0.0205.csv");
    frost_tests::check(
        n_adaptations >= 2 && at.size() > before.size() && after.size() == at.size(),
        "the grid adapts during the run, and its adaptation at t = 0.02 s splits points");
    frost_tests::check(n_points > 0 && rve_count("whole/rves.csv") == n_points,
                       "every point has exactly one RVE at the end");
    // The points before the adaptation keep their rows (child 0 keeps its parent's id, the
    // others are numbered after the largest): the rows beyond are the new children. A child
    // holds its parent's stress at the split; one packing's RVE made anew would answer the next
    // increment from the packing's stress (every point's at t = 0), so the child would move by
    // about its parent's distance from that stress. Children of parents more than 20 kPa from it:
    std::vector<double> ratios;
    const auto          packing = stresses("whole/particles_t=0.csv").at(0);
    for (std::size_t k = before.size(); k < at.size() && k < after.size(); ++k)
    {
      const double gap = distance(at[k], packing);
      if (gap > 2e4)
        ratios.push_back(distance(after[k], at[k]) / gap);
    }
    std::sort(ratios.begin(), ratios.end());
    const double median = ratios.empty() ? 1.0 : ratios[ratios.size() / 2];
    std::printf("%zu children of parents more than 20 kPa from the packing's stress: their "
                "stresses move in the next step by %.2f (median) of that distance\n",
                ratios.size(),
                median);
    frost_tests::check(ratios.size() >= 6 && median < 0.5,
                       "the new children continue from their parents' RVEs");
    frost_tests::check(rve_count("whole/rves.csv", "0.02") == at.size(),
                       "their RVEs exist at the split (rves.csv at t = 0.02 s, after the "
                       "adaptation and before the next DEM step, counts every point)");

    for (const char *file : {"probes.csv", "rves.csv"})
    {
      const std::string a = frost_tests::read_file(std::string("whole/") + file);
      frost_tests::check(!a.empty() &&
                             frost_tests::read_file(std::string("restarted/") + file) == a,
                         std::string("the restarted run writes bitwise the ") + file +
                             " of the uninterrupted one");
      std::printf("%s: FNV-1a %016llx\n",
                  file,
                  static_cast<unsigned long long>(frost::dem::fnv1a(a.data(), a.size())));
    }
    frost_tests::check(restarted == whole, "the restarted run reports the same adaptations");
    std::cout << whole << std::endl;
  }
  return frost_tests::finish();
}
