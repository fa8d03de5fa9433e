// Explicit MPM heat conduction (Eq. 7 without phase change), on the paper's 1D column (0.02 m x 1
// m, 50 cells, 2 x 2 points per cell), at half the critical time step:
// 1. heated top (T = 50 C), insulated bottom, T_0 = 0: the points' temperatures against the series
//    T = T_s [1 - sum 4 / ((2n+1) pi) sin(xi_n z) exp(-xi_n^2 D t)], xi_n = (2n+1) pi / (2h),
//    z the depth, D = kappa_m / C_m, at D t / h^2 = 0.05 and 0.2;
// 2. a heat flux q into the top of an otherwise insulated column: the points' heat content grows
//    by exactly q * width * t, with the APIC and with the FLIP transfer.
// The points' temperatures are compared (APIC, the default), not only the grid's.
#include <frost/mpm/heat_transfer.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <frost_tests.h>

using namespace frost;

namespace
{
  struct Column
  {
    mpm::BackgroundGrid<2> grid{MPI_COMM_WORLD};
    mpm::MaterialPoints<2> points{grid};
    explicit Column(const physics::MaterialParameters &material)
    {
      mpm::GridParameters<2> g;
      g.lower = dealii::Point<2>(0, 0);
      g.upper = dealii::Point<2>(0.02, 1.0);
      g.cells = {1, 50};
      grid.create(g);
      mpm::MaterialPointParameters p;
      p.points_per_direction = 2;
      p.initial_temperature  = "0";
      points.generate(p, material);
    }
  };
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using Layout = mpm::PropertyLayout<2>;
  physics::MaterialParameters material;
  material.phase_change = false;
  const auto   n        = physics::VolumeFractions::of(material.porosity, 1.0);
  const double D        = physics::thermal_conductivity(material.phases, n) /
                   physics::heat_capacity(material.phases, n);

  {
    Column                 column(material);
    mpm::ThermalParameters thermal;
    thermal.enabled           = true;
    thermal.fixed_temperature = "top: 50";
    mpm::HeatTransfer<2> heat(column.grid, material, thermal);
    const double         dt = 0.5 * heat.critical_time_step();
    std::cout << "critical time step " << frost_tests::sig(heat.critical_time_step(), 4) << " s"
              << std::endl;
    double t = 0;
    for (const double Dt : {0.05, 0.2})
    {
      const double t_end = Dt / D;
      while (t < t_end * (1 - 1e-12))
      {
        const double step = std::min(dt, t_end - t);
        heat.step(column.points, t, step);
        t += step;
      }
      double max_error = 0;
      for (const auto &p : column.points.particle_handler)
      {
        const double z     = 1.0 - p.get_location()[1];
        double       exact = 1;
        for (int k = 0; k < 200; ++k)
        {
          const double xi = (2 * k + 1) * M_PI / 2;
          exact -= 4 / ((2 * k + 1) * M_PI) * std::sin(xi * z) * std::exp(-xi * xi * D * t);
        }
        max_error =
            std::max(max_error, std::abs(p.get_properties()[Layout::temperature] - 50 * exact));
      }
      frost_tests::check(max_error < 0.005 * 50,
                         "D t / h^2 = " + frost_tests::sig(Dt, 2) + ": largest error / T_s = " +
                             frost_tests::sig(max_error / 50, 3) + " < 0.5%");
    }
  }

  for (const auto transfer :
       {mpm::ThermalParameters::Transfer::apic, mpm::ThermalParameters::Transfer::flip})
  {
    Column                 column(material);
    mpm::ThermalParameters thermal;
    thermal.enabled   = true;
    thermal.transfer  = transfer;
    thermal.heat_flux = "top: 100";
    mpm::HeatTransfer<2> heat(column.grid, material, thermal);
    const double dt = 0.5 * heat.critical_time_step(), H0 = heat.heat_content(column.points);
    double       t = 0;
    for (int k = 0; k < 400; ++k, t += dt)
      heat.step(column.points, t, dt);
    frost_tests::check_close(
        std::string(transfer == mpm::ThermalParameters::Transfer::apic ? "APIC" : "FLIP") +
            ": heat gained / (q width t)",
        (heat.heat_content(column.points) - H0) / (100 * 0.02 * t),
        1.0,
        1e-10);
  }
  return frost_tests::finish();
}
