// The cyclic thermal example (paper Sec. 6.2, examples/cyclic_thermal), reduced: 1 m cells,
// 60-grain RVEs, one cycle. The parameter files of the example are read as they are and only these
// entries are overridden. MPM-DEM and MPM must agree on what the paper reports:
// - the temperature at M0 is the same to 0.01 C, 0.1% of the source's amplitude (the stress model
//   changes it only through the porosity and the convection by the Darcy flow);
// - cooling first: at M0 next to the source the soil contracts (settles, negative pore pressure)
//   at t = 0.25 s and expands (heaves, positive pore pressure) at t = 0.75 s;
// - the far point B6 responds late and weakly: |p| there stays below that at M0;
// - the MPM-DEM pore pressure and displacement at M0 follow MPM's within 20% of its peak.
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <iostream>
#include <sstream>

#include "consolidation_tools.h"

using consolidation::value_at;

namespace
{
  std::map<std::string, std::vector<double>>
  run(const std::string &file, const std::string &directory, const std::string &extra)
  {
    dealii::ParameterHandler prm;
    prm.declare_entry("Scene", "mpm");
    frost::Scene<2>::declare_parameters(prm);
    prm.parse_input(std::string(FROST_SOURCE_DIR) + "/examples/cyclic_thermal/" + file);
    prm.parse_input_from_string("subsection Grid\n  set Cells = 12, 9\nend\n"
                                "subsection Simulation control\n  set End time = 1\nend\n"
                                "subsection Output\n  set Directory = " +
                                directory +
                                "\n  set Output interval = 0\n  set Progress = false\n"
                                "  set Timer summary = false\nend\n"
                                "subsection Checkpoint\n  set Interval = 0\nend\n" +
                                extra);
    std::ostringstream log;
    auto              *previous = std::cout.rdbuf(log.rdbuf());
    frost::Scene<2>(prm, MPI_COMM_WORLD).run();
    std::cout.rdbuf(previous);
    return consolidation::read_csv(directory + "/probes.csv");
  }

  double
  peak(const std::map<std::string, std::vector<double>> &csv, const std::string &field)
  {
    double m = 0;
    for (const double v : csv.at(field))
      m = std::max(m, std::abs(v));
    return m;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const auto                               mpm = run("mpm.prm", "mpm", "");
  const auto                               dem = run("mpm_dem.prm",
                       "mpm_dem",
                       "subsection DEM RVE\n  subsection Packing\n    set Number of grains = 60\n"
                                                     "  end\nend\n");

  double dT = 0;
  for (const double t : {0.25, 0.5, 0.75, 1.0})
    dT = std::max(dT, std::abs(value_at(mpm, "M0:T", t) - value_at(dem, "M0:T", t)));
  frost_tests::check(dT <= 1e-2,
                     "the temperature at M0 is the same in MPM and MPM-DEM to 0.1% of the source "
                     "amplitude (the stress model enters only through porosity and convection)");
  frost_tests::check(value_at(mpm, "M0:T", 0.25) < 1 && value_at(mpm, "M0:T", 0.75) > 9,
                     "M0 follows the source: below 1 C at t = 0.25 s, above 9 C at t = 0.75 s");
  for (const auto *r : {&mpm, &dem})
  {
    const std::string name = r == &mpm ? "MPM" : "MPM-DEM";
    frost_tests::check(value_at(*r, "M0:p", 0.25) < 0 && value_at(*r, "M0:uy", 0.25) < 0,
                       name + ": cooling contracts the soil at M0 (p < 0, settlement) at 0.25 s");
    frost_tests::check(value_at(*r, "M0:p", 0.75) > 0 && value_at(*r, "M0:uy", 0.75) > 0,
                       name + ": heating expands it (p > 0, heave) at 0.75 s");
    frost_tests::check(peak(*r, "B6:p") < peak(*r, "M0:p"),
                       name + ": the far point B6 responds more weakly than M0");
  }
  double      e_p = 0, e_u = 0;
  const auto &time = mpm.at("time");
  for (std::size_t k = 0; k < time.size(); ++k)
  {
    e_p = std::max(e_p, std::abs(mpm.at("M0:p")[k] - value_at(dem, "M0:p", time[k])));
    e_u = std::max(e_u, std::abs(mpm.at("M0:uy")[k] - value_at(dem, "M0:uy", time[k])));
  }
  std::printf("M0: largest difference MPM-DEM - MPM: p %.1f%% and uy %.1f%% of MPM's peak\n",
              100 * e_p / peak(mpm, "M0:p"),
              100 * e_u / peak(mpm, "M0:uy"));
  frost_tests::check(e_p <= 0.2 * peak(mpm, "M0:p"),
                     "MPM-DEM pore pressure at M0 within 20% of MPM's peak");
  frost_tests::check(e_u <= 0.2 * peak(mpm, "M0:uy"),
                     "MPM-DEM displacement at M0 within 20% of MPM's peak");
  return frost_tests::finish();
}
