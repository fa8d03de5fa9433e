// The freezing column of tests/mpm/phase_change_column (9 m, top held at -5 C from 0 C, against
// the independent enthalpy reference of contrib/reference at 0.02 m) on an adaptive grid: 0.2 m
// cells refined two levels (to 0.05 m) where S_c is inside the band 0.02-0.98 or the temperature
// changes by more than 5 C/m across a cell, every 10 steps, the points of refined cells split.
// With 'Refine at fixed temperatures' (the default) the top cells are at 0.05 m from the start.
//
// Checked at t = 0.05 and 0.1 s: every point within 0.15 C of the reference (the verification
// bound of the uniform grids), the front (S_l = 1/2) within one point spacing of the finest
// cells (0.025 m), and fewer points than the uniform grid of the finest cells (720).
// Broken once: with the top cells split during the run instead (refine_at_fixed_temperatures =
// false) the error is 0.23 C and the front 0.04 m ahead at t = 0.05 s.
#include <freezing_column.h>
#include <frost_tests.h>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using Indicator = frost::mpm::AdaptiveRefinementParameters::Indicator;
  freezing_column::Case c;
  c.dt                  = 2.5e-5;
  c.adaptive.indicators = {Indicator::ice_saturation_band, Indicator::temperature_gradient};
  c.adaptive.temperature_gradient = 5;
  c.adaptive.maximum_level        = 2;
  c.adaptive.interval             = 10;
  for (const auto &s : freezing_column::run(c, {0.05, 0.1}))
  {
    const std::string at = "t = " + frost_tests::sig(s.time, 2) + " s: ";
    frost_tests::check(s.max_error < 0.15, at + "every point within 0.15 C of the reference");
    frost_tests::check(std::abs(s.front - s.front_ref) < 0.025,
                       at + "the front within 0.025 m of the reference's");
    frost_tests::check(s.points < 720 && s.cells > 45,
                       at + "the grid refined, with fewer points than the uniform 0.05 m grid");
  }
  return frost_tests::finish();
}
