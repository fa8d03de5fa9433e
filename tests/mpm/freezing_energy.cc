// Energy balance of freezing (Eq. 7 with the SFCC of Eq. 3): a column at +1 C loses heat through
// its top at q = -200 W/m^2 until its upper part is frozen; the change of the points' energy,
// latent heat included (e = int C_m dT - rho_c L_f phi (1 - S_l)), equals the heat that left, q
// width t. The latent heat is carried by the apparent capacity C_m + rho_c L_f phi dS_l/dT of the
// explicit step, so the balance holds to the time-discretisation error; the test also checks that
// ice formed.
#include <frost/mpm/heat_transfer.h>

#include <deal.II/base/mpi.h>

#include <frost_tests.h>

using namespace frost;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  physics::MaterialParameters              material; // Table 2, SFCC with P_0 = 100 kPa, lambda 0.4
  mpm::BackgroundGrid<2>                   grid(MPI_COMM_WORLD);
  mpm::GridParameters<2>                   g;
  g.upper = dealii::Point<2>(0.02, 1.0);
  g.cells = {1, 50};
  grid.create(g);
  mpm::MaterialPoints<2>       points(grid);
  mpm::MaterialPointParameters p;
  p.initial_temperature = "1";
  points.generate(p, material);

  mpm::ThermalParameters thermal;
  thermal.enabled   = true;
  thermal.heat_flux = "top: -200";
  mpm::HeatTransfer<2> heat(grid, material, thermal);
  const double         dt = 0.25 * heat.critical_time_step(), E0 = heat.energy(points);
  double               t = 0;
  for (int k = 0; k < 2000; ++k, t += dt)
    heat.step(points, t, dt);

  double min_T = 1e300, min_Sl = 1;
  for (const auto &q : points.particle_handler)
  {
    min_T  = std::min(min_T, q.get_properties()[mpm::PropertyLayout<2>::temperature]);
    min_Sl = std::min(min_Sl, q.get_properties()[mpm::PropertyLayout<2>::liquid_saturation]);
  }
  frost_tests::check(min_T < -1 && min_Sl < 0.2,
                     "the top of the column froze (T < -1 C, S_l < 0.2)");
  frost_tests::check_close("energy change / heat out (q width t)",
                           (heat.energy(points) - E0) / (-200 * 0.02 * t),
                           1.0,
                           0.01);
  return frost_tests::finish();
}
