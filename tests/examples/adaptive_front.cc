// examples/adaptive_front to t = 0.1 s against its uniform grid of the finest cells
// (uniform_fine.prm, 0.25 m everywhere): the adaptive grid refines next to the source before the
// first step and follows the front, keeps the grain mass exactly, and gives the uniform grid's
// answer where the soil freezes: the temperature at M0 and M1 within 0.15 C (the bound of the
// phase-change verification) and the heave of S0 within 2% of the uniform grid's (the goal of
// issue 19), with fewer cells and points than the uniform grid. The pore pressure at M0 is
// printed, not bounded: its early swings depend on the coarse far field (measured: up to 6% of
// the uniform grid's largest magnitude, examples/adaptive_front/README.md). The same for the pair
// with the quickstart's DEM RVEs (adaptive_rves.prm, uniform_fine_rves.prm), which also checks
// that every point has its RVE at the end.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  struct Run
  {
    frost_tests::CommandResult       result;
    std::vector<std::string>         columns;
    std::vector<std::vector<double>> rows;
    unsigned long long               cells = 0, points = 0, grain_0 = 0, points_now = 0, rves = 0;
    double                           grain_start = 0, grain_now = 0;
    unsigned int                     adaptations = 0, level = 0;

    double
    at(const std::size_t row, const std::string &column) const
    {
      for (std::size_t c = 0; c < columns.size(); ++c)
        if (columns[c] == column)
          return rows[row][c];
      return std::nan("");
    }
  };

  Run
  run(const std::string &file, const std::string &directory)
  {
    // Run from the example's folder, as its README says, so that the files' own includes
    // resolve there; the wrapper and the results stay here.
    const std::string folder = std::string(FROST_SOURCE_DIR) + "/examples/adaptive_front/";
    const std::string here   = std::filesystem::current_path().string() + "/";
    std::ofstream(here + directory + ".prm")
        << "include " << file << "\n"
        << "subsection Simulation control\n  set End time = 0.1\nend\n"
        << "subsection Output\n  set Directory = " << here + directory
        << "\n  set Overwrite = true\n  set Progress = false\n  set Timer summary = false\n"
        << "  set Output interval = 0\nend\n";
    Run r;
    r.result = frost_tests::run_command("cd '" + folder + "' && " + FROST_EXECUTABLE + " '" + here +
                                        directory + ".prm'");
    const std::string &out = r.result.output;
    const auto         g   = out.find("Grid: ");
    if (g != std::string::npos)
      std::sscanf(out.c_str() + g, "Grid: %llu cells", &r.cells);
    const auto p = out.find("material points: ");
    if (p != std::string::npos)
      std::sscanf(out.c_str() + p, "material points: %llu", &r.points);
    const auto m = out.find("Grain mass: ");
    if (m != std::string::npos)
      std::sscanf(out.c_str() + m,
                  "Grain mass: %lf kg at the start, %lf kg now",
                  &r.grain_start,
                  &r.grain_now);
    const auto a = out.find("Adaptive refinement: ");
    if (a != std::string::npos)
    {
      unsigned long long now = 0, most = 0;
      std::sscanf(out.c_str() + a,
                  "Adaptive refinement: %u adaptations; now %llu cells (at most %llu) to level %u",
                  &r.adaptations,
                  &now,
                  &most,
                  &r.level);
      r.cells      = std::max(r.cells, most);
      const auto n = out.find("cells (at most", a);
      const auto q = out.find(", ", out.find("to level", n));
      if (q != std::string::npos)
        std::sscanf(out.c_str() + q, ", %llu points", &r.points_now);
    }
    const auto v = out.find("RVEs: ");
    if (v != std::string::npos)
      std::sscanf(out.c_str() + v, "RVEs: %llu", &r.rves);
    std::ifstream in(directory + "/probes.csv");
    std::string   line;
    if (std::getline(in, line))
    {
      std::stringstream header(line);
      for (std::string c; std::getline(header, c, ',');)
        r.columns.push_back(c);
    }
    while (std::getline(in, line))
    {
      std::stringstream   s(line);
      std::vector<double> row;
      for (std::string c; std::getline(s, c, ',');)
        row.push_back(std::stod(c));
      r.rows.push_back(row);
    }
    return r;
  }
} // namespace


namespace
{
  /// Runs @p adaptive_file and @p uniform_file to t = 0.1 s and checks what the example shows;
  /// @p with prefixes the lines of the second pair.
  void
  compare(const std::string &adaptive_file,
          const std::string &uniform_file,
          const std::string &with,
          const bool         rves)
  {
    const std::string tag      = rves ? "-rves" : "";
    const Run         adaptive = run(adaptive_file, "adaptive" + tag);
    const Run         uniform  = run(uniform_file, "uniform" + tag);
    frost_tests::check(adaptive.result.status == 0 && uniform.result.status == 0,
                       with + "both runs finish");
    frost_tests::check(adaptive.level == 1 && adaptive.adaptations >= 2,
                       with + "the grid adapted " + std::to_string(adaptive.adaptations) +
                           " times during the run, to level 1");
    frost_tests::check(adaptive.cells < uniform.cells && adaptive.points < uniform.points,
                       with + "fewer cells and points than the uniform grid (at most " +
                           std::to_string(adaptive.cells) + " cells against " +
                           std::to_string(uniform.cells) + ")");
    frost_tests::check(adaptive.grain_start > 0 && adaptive.grain_now == adaptive.grain_start,
                       with + "the grain mass is kept exactly");
    if (rves)
      frost_tests::check(adaptive.rves > 0 && adaptive.rves == adaptive.points_now,
                         with + "every point has its RVE at the end (" +
                             std::to_string(adaptive.rves) + ")");
    frost_tests::check(!adaptive.rows.empty() && adaptive.rows.size() == uniform.rows.size(),
                       with + "both runs recorded the same probe times");
    if (adaptive.rows.empty() || adaptive.rows.size() != uniform.rows.size())
      return;

    double dT = 0, dp = 0, p_max = 0;
    for (std::size_t k = 0; k < adaptive.rows.size(); ++k)
    {
      for (const char *probe : {"M0:T", "M1:T"})
        dT = std::max(dT, std::abs(adaptive.at(k, probe) - uniform.at(k, probe)));
      dp    = std::max(dp, std::abs(adaptive.at(k, "M0:p") - uniform.at(k, "M0:p")));
      p_max = std::max(p_max, std::abs(uniform.at(k, "M0:p")));
    }
    const std::size_t last    = uniform.rows.size() - 1;
    const double      heave_a = adaptive.at(last, "S0:uy"), heave_u = uniform.at(last, "S0:uy");
    frost_tests::check(uniform.at(last, "M0:Sl") < 0.5, with + "M0 has frozen by t = 0.1 s");
    frost_tests::check(dT < 0.15,
                       with + "M0 and M1: temperature within 0.15 C of the uniform grid");
    frost_tests::check(heave_u > 0 && std::abs(heave_a - heave_u) < 0.02 * heave_u,
                       with + "S0 heave at t = 0.1 s within 2% of the uniform grid's");
    std::printf("%slargest |dT| at M0, M1: %s C; S0 heave %s mm (uniform %s mm); largest |dp| at "
                "M0 %s of %s kPa\n",
                with.c_str(),
                frost_tests::sig(dT, 2).c_str(),
                frost_tests::sig(heave_a * 1e3, 3).c_str(),
                frost_tests::sig(heave_u * 1e3, 3).c_str(),
                frost_tests::sig(dp / 1e3, 2).c_str(),
                frost_tests::sig(p_max / 1e3, 3).c_str());
  }
} // namespace


int
main()
{
  compare("adaptive.prm", "uniform_fine.prm", "", false);
  compare("adaptive_rves.prm", "uniform_fine_rves.prm", "with RVEs: ", true);
  return frost_tests::finish();
}
