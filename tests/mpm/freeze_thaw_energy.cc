// Energy balance over a freeze-thaw cycle (Eq. 7 with the SFCC of Eq. 3): a column at +1 C loses
// heat through its top at q = 200 W/m^2 until its upper part is frozen, then gains it back at the
// same rate for the same time. The energy of the points, latent heat included (e = int C_m dT -
// rho_c L_f phi (1 - S_l)), follows the heat that crossed the top: -q width t after the freezing
// half, within 1%, and back to its initial value after the thaw, within 1% of q width t. The top,
// where the heat comes back, thaws: its ice melts.
#include <frost/mpm/heat_transfer.h>

#include <deal.II/base/mpi.h>

#include <frost_tests.h>

using namespace frost;

namespace
{
  struct Extremes
  {
    double S_c = 0, T = 1e300, top_S_c = 0, top_y = -1;
  };

  /// Largest ice saturation and lowest temperature over the points, and the ice saturation of the
  /// highest point.
  Extremes
  extremes(const mpm::MaterialPoints<2> &points)
  {
    Extremes e;
    for (const auto &q : points.particle_handler)
    {
      const double S_c = 1 - q.get_properties()[mpm::PropertyLayout<2>::liquid_saturation];
      e.S_c            = std::max(e.S_c, S_c);
      e.T              = std::min(e.T, q.get_properties()[mpm::PropertyLayout<2>::temperature]);
      if (q.get_location()[1] > e.top_y)
      {
        e.top_y   = q.get_location()[1];
        e.top_S_c = S_c;
      }
    }
    return e;
  }
} // namespace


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

  // The flux switches sign at t_half: out while freezing, in while thawing.
  mpm::ThermalParameters thermal;
  thermal.enabled = true;
  mpm::HeatTransfer<2> probe(grid, material, thermal);
  const double         dt = 0.25 * probe.critical_time_step(), t_half = 2000 * dt;
  thermal.heat_flux = "top: 200 * (2 * (t >= " + frost_tests::sig(t_half, 17) + ") - 1)";
  mpm::HeatTransfer<2> heat(grid, material, thermal);
  const double         E0 = heat.energy(points), Q = 200 * 0.02 * t_half;

  double t = 0;
  for (int k = 0; k < 2000; ++k, t += dt)
    heat.step(points, t, dt);
  const auto   frozen = extremes(points);
  const double E_half = heat.energy(points);
  for (int k = 0; k < 2000; ++k, t += dt)
    heat.step(points, t, dt);
  const auto   thawed = extremes(points);
  const double E_end  = heat.energy(points);

  frost_tests::check(frozen.S_c > 0.8 && frozen.T < -1 && frozen.top_S_c > 0.8,
                     "after the freezing half the top is frozen (S_c > 0.8, T < -1 C)");
  frost_tests::check_close("freezing half: energy change / (-q width t)",
                           (E_half - E0) / -Q,
                           1.0,
                           0.01);
  frost_tests::check(std::abs(E_end - E0) < 0.01 * Q,
                     "after the thaw the energy is back to its initial value within 1% of q "
                     "width t: " +
                         frost_tests::sig((E_end - E0) / Q, 2));
  frost_tests::check(thawed.top_S_c == 0 && thawed.S_c < frozen.S_c,
                     "the top thaws: S_c of the highest point " +
                         frost_tests::sig(frozen.top_S_c, 3) + " frozen, " +
                         frost_tests::sig(thawed.top_S_c, 3) + " thawed");
  return frost_tests::finish();
}
