// examples/grid_and_points, two steps instead of a hundred: the points are generated where the
// region holds and nowhere else (their number against a count of the 0.1 m lattice below the
// sloping surface y = 9 - 0.1 x), each carries the mass of its soil (the total against that count
// times 0.01 m^2 times the saturated mixture density, Eq. 4's volume fractions with S_l = 1, as
// the initial temperature is at or above 0 C everywhere), and the transfer to the grid conserves
// it (nodal sum against point sum).
#include <frost/scene/scene.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <cstdio>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <string>

int
main()
{
  const std::string folder = std::string(FROST_SOURCE_DIR) + "/examples/grid_and_points/";
  std::ofstream("reduced.prm") << "include " << folder << "grid_and_points.prm\n"
                               << "subsection Simulation control\n  set End time = 0.02\nend\n"
                               << "subsection Output\n  set Directory = results\n"
                               << "  set Overwrite = true\n  set Progress = false\n"
                               << "  set Timer summary = false\nend\n";
  const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " reduced.prm");
  frost_tests::check(r.status == 0, "the reduced example runs");

  unsigned int n_points    = 0;
  double       mass_points = 0, mass_grid = 0;
  const auto   at = r.output.find("material points: ");
  if (at != std::string::npos)
    std::sscanf(r.output.c_str() + at, "material points: %u", &n_points);
  const auto m = r.output.find("mass on points ");
  if (m != std::string::npos)
    std::sscanf(r.output.c_str() + m,
                "mass on points %lf kg, on grid %lf kg",
                &mass_points,
                &mass_grid);

  // The lattice of 2 x 2 points in 0.2 m cells of the 12 m x 10 m grid.
  unsigned int expected = 0;
  for (unsigned int i = 0; i < 120; ++i)
    for (unsigned int j = 0; j < 100; ++j)
      if (0.05 + 0.1 * j < 9 - 0.1 * (0.05 + 0.1 * i))
        ++expected;
  frost_tests::check(n_points == expected,
                     "points: " + std::to_string(n_points) + " (lattice count " +
                         std::to_string(expected) + ")");

  dealii::ParameterHandler prm;
  prm.declare_entry("Scene", "mpm");
  frost::Scene<2>::declare_parameters(prm);
  prm.parse_input(folder + "grid_and_points.prm");
  prm.enter_subsection("Material");
  const double phi = prm.get_double("Porosity"), rho_s = prm.get_double("Grain density"),
               rho_l = prm.get_double("Water density");
  prm.leave_subsection();
  frost_tests::check_close("mass on the points (kg)",
                           mass_points,
                           expected * 0.01 * ((1 - phi) * rho_s + phi * rho_l),
                           1e-9);
  frost_tests::check_close("mass on the grid (kg)", mass_grid, mass_points, 1e-9);
  return frost_tests::finish();
}
