// examples/freeze_thaw, reduced_medium.prm (0.5 m cells, 100-grain RVEs) for the first quarter of
// its first cycle (to t = 0.25 s, the source cooling to -5 C), run from the example's folder as
// its README says. What the example shows there:
// - the front at y = 6 m (S_l = 1/2 along the row of points there, from the snapshot) lies
//   between 1 m and 2 m from the source: the independent enthalpy reference of the same thermal
//   problem puts it at 1.39 m at t = 0.25 s (doc/mpm.md, "The thermal part of the Sec. 7 scene
//   in 2D"); M1 is frozen (S_l < 1/2);
// - the ground heaves, most next to the source (S0 above S1, both up);
// - ice bonds form in the RVEs;
// - the grain mass is conserved exactly;
// - where_needed_five_cycles.py finds the deviations of a shifted copy of the run.
// Then adaptive_medium.prm, reduced likewise, for its first 0.02 s (see below).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "../mpm/consolidation_tools.h"

int
main()
{
  namespace fs              = std::filesystem;
  const std::string folder  = std::string(FROST_SOURCE_DIR) + "/examples/freeze_thaw";
  const std::string results = (fs::current_path() / "results").string();
  const std::string file    = (fs::current_path() / "reduced.prm").string();
  std::ofstream(file) << "include reduced_medium.prm\n"
                      << "subsection Simulation control\n  set End time = 0.25\nend\n"
                      << "subsection Output\n  set Directory = " << results << "\n"
                      << "  set Overwrite = true\n  set Output interval = 0\n"
                      << "  set Snapshot times = 0.25\n  set Progress = false\n"
                      << "  set Timer summary = false\nend\n";
  const auto r =
      frost_tests::run_command("cd '" + folder + "' && " + FROST_EXECUTABLE + " '" + file + "'");
  frost_tests::check(r.status == 0, "the reduced example runs from its folder");

  const auto   probes = consolidation::read_csv(results + "/probes.csv");
  const auto   at = [&](const std::string &c) { return consolidation::value_at(probes, c, 0.25); };
  const double S_l_1 = at("M1:Sl"), S_l_2 = at("M2:Sl");
  std::printf("t = 0.25 s: S_l = %.3f at M1 (1 m), %.3f at M2 (2 m); heave %.1f mm at S0, "
              "%.1f mm at S1\n",
              S_l_1,
              S_l_2,
              1e3 * at("S0:uy"),
              1e3 * at("S1:uy"));
  // The front along the row of points nearest y = 6 m: where S_l passes 1/2, interpolated
  // between the points (the probes M1 and M2 each lie midway between two points, and which of the
  // two a probe follows is a tie).
  const auto snap = consolidation::read_csv(results + "/particles_t=0.25.csv");
  double     row  = 1e300;
  for (const double y : snap.at("y"))
    if (std::abs(y - 6) < std::abs(row - 6))
      row = y;
  std::vector<std::pair<double, double>> line;
  for (std::size_t k = 0; k < snap.at("y").size(); ++k)
    if (std::abs(snap.at("y")[k] - row) < 0.05)
      line.emplace_back(snap.at("x")[k], snap.at("Sl")[k]);
  std::sort(line.begin(), line.end());
  double front = -1;
  for (std::size_t k = 0; k + 1 < line.size() && front < 0; ++k)
    if (line[k].second < 0.5 && line[k + 1].second >= 0.5)
      front = line[k].first + (0.5 - line[k].second) / (line[k + 1].second - line[k].second) *
                                  (line[k + 1].first - line[k].first);
  std::printf("front (S_l = 1/2) along y = %.2f m: %.2f m from the source\n", row, front);
  frost_tests::check(front > 1 && front < 2 && S_l_1 < 0.5,
                     "the front at y = 6 m lies between 1 and 2 m from the source (reference: "
                     "1.39 m), M1 frozen");
  frost_tests::check(at("S0:uy") > at("S1:uy") && at("S1:uy") > 0,
                     "the ground heaves, most next to the source");

  unsigned int intact = 0, formed = 0;
  const auto   bonds = r.output.find("intact bonds ");
  if (bonds != std::string::npos)
    std::sscanf(r.output.c_str() + bonds, "intact bonds %u, formed %u", &intact, &formed);
  frost_tests::check(intact > 0 && formed >= intact, "ice bonds form in the RVEs");

  const auto [m_start, m_now] = consolidation::grain_masses(r.output);
  frost_tests::check(m_start > 0 && m_start == m_now, "the grain mass is conserved exactly");

  // The side-by-side script of the five cycles (where_needed_five_cycles.py): this run against a
  // copy of it with S0 raised by 1 mm and M0's pore pressure by 30 kPa at every record, with
  // logs made of the run's own report; and a directory without probes refused, naming it.
  {
    const std::string shifted = results + "-shifted";
    fs::create_directories(shifted);
    fs::copy_file(results + "/rves.csv",
                  shifted + "/rves.csv",
                  fs::copy_options::overwrite_existing);
    // Every column as it is printed, S0's heave and M0's pressure shifted (the script reads the
    // columns by name, so their order may change).
    auto          probes_table = consolidation::read_table(results + "/probes.csv");
    std::ofstream out(shifted + "/probes.csv");
    const auto   &columns = probes_table.text;
    for (auto c = columns.begin(); c != columns.end(); ++c)
      out << (c == columns.begin() ? "" : ",") << c->first;
    out << '\n';
    for (std::size_t k = 0; k < columns.begin()->second.size(); ++k)
    {
      for (auto c = columns.begin(); c != columns.end(); ++c)
      {
        const double shift = c->first == "S0:uy" ? 1e-3 : c->first == "M0:p" ? 3e4 : 0.0;
        char         value[40];
        std::snprintf(value, sizeof(value), "%.12g", probes_table.number[c->first][k] + shift);
        out << (c == columns.begin() ? "" : ",") << (shift != 0 ? value : c->second[k]);
      }
      out << '\n';
    }
    out.close();
    const std::string log = results + "-report.log";
    std::ofstream(log) << r.output << "\tElapsed (wall clock) time (h:mm:ss or m:ss): 0:10.00\n"
                       << "\tMaximum resident set size (kbytes): 100000\n";
    const std::string script = "/usr/bin/python3 '" + folder + "/where_needed_five_cycles.py' ";
    const auto c = frost_tests::run_command(script + "'" + results + "' '" + shifted + "' '" + log +
                                            "' '" + log + "'");
    frost_tests::check(
        c.status == 0 && c.output.find("largest deviation 1.00 mm") != std::string::npos &&
            c.output.find("M0:p: mean deviation 30.0 kPa, largest 30.0 kPa") != std::string::npos &&
            c.output.find("100.0% of the records more than 20 kPa off") != std::string::npos &&
            c.output.find("M1:p: mean deviation 0.0 kPa, largest 0.0 kPa") != std::string::npos &&
            c.output.find("| where needed | ") != std::string::npos &&
            c.output.find("| 10 s (1.00) | 0.10 GB (1.00) |") != std::string::npos,
        "where_needed_five_cycles.py finds S0 1 mm and M0 30 kPa off at every "
        "record of a shifted copy, M1 not, and reads the costs of the logs");
    const auto missing =
        frost_tests::run_command(script + "'" + results + "' '" + results + "-none'");
    frost_tests::check(missing.status != 0 &&
                           missing.output.find("no " + results + "-none/probes.csv") !=
                               std::string::npos,
                       "and refuses a directory without probes.csv, naming it");
  }

  // adaptive_medium.prm, its RVEs reduced to 100 grains, through its preparation stage and the
  // first 0.02 s: the grid starts refined along the surface and the source, adapts during the run
  // from 0.8 m to 0.2 m (level 2), only where something happens, keeps fewer cells than
  // medium.prm's uniform 0.2 m grid (2820), gives every point its RVE and keeps the grain mass
  // exactly.
  const std::string adaptive = (fs::current_path() / "adaptive.prm").string();
  std::ofstream(adaptive) << "include adaptive_medium.prm\n"
                          << "subsection Simulation control\n  set End time = 0.02\nend\n"
                          << "subsection DEM RVE\n  subsection Packing\n"
                          << "    set Number of grains = 100\n  end\nend\n"
                          << "subsection Output\n  set Directory = " << results << "-adaptive\n"
                          << "  set Overwrite = true\n  set Output interval = 0\n"
                          << "  set Snapshot times =\n  set Progress = false\n"
                          << "  set Timer summary = false\nend\n";
  const auto   a = frost_tests::run_command("cd '" + folder + "' && " + FROST_EXECUTABLE + " '" +
                                          adaptive + "'");
  unsigned int adaptations = 0, level = 0;
  unsigned long long cells = 0, most = 0, n_points = 0, rves = 0;
  const auto         line_at = a.output.find("Adaptive refinement: ");
  if (line_at != std::string::npos)
    std::sscanf(a.output.c_str() + line_at,
                "Adaptive refinement: %u adaptations; now %llu cells (at most %llu) to level %u, "
                "%llu points",
                &adaptations,
                &cells,
                &most,
                &level,
                &n_points);
  const auto rves_at = a.output.find("RVEs: ");
  if (rves_at != std::string::npos)
    std::sscanf(a.output.c_str() + rves_at, "RVEs: %llu", &rves);
  std::printf("adaptive_medium.prm to t = 0.02 s: %u adaptations, at most %llu cells, %llu points "
              "and %llu RVEs at the end\n",
              adaptations,
              most,
              n_points,
              rves);
  frost_tests::check(a.status == 0 && level == 2 && most < 2820,
                     "adaptive_medium.prm runs, adapting to 0.2 m with fewer cells than the "
                     "uniform grid");
  // Every 50 steps from t = -0.05 s: five adaptations in the preparation stage, where nothing
  // changes (the grid changed at each while a pinned coarse cell's children were not pinned, and
  // on the 0.8 m grid while one family next to the 0.2 m strip was coarsened and then refined
  // again by p4est's corner balance), and two after t = 0, where the front forms.
  frost_tests::check(adaptations == 2,
                     "its grid changes at the two adaptations after t = 0 and at none of the "
                     "five before");
  frost_tests::check(n_points > 0 && rves == n_points, "every point of it has its RVE");
  const auto [a_start, a_now] = consolidation::grain_masses(a.output);
  frost_tests::check(a_start > 0 && a_start == a_now, "its grain mass is conserved exactly");
  return frost_tests::finish();
}
