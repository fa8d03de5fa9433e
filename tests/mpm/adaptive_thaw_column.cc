// The thaw of tests/mpm/phase_change_column (the 9 m column frozen at -5 C, its top held at +5 C
// from t = 0) on an adaptive grid: 0.2 m cells refined two levels (to 0.05 m) where S_c is
// inside the band 0.05-0.9 or the temperature changes by more than 2 C/m across a cell, every 10
// steps, the points of refined cells split and those of coarsened cells merged. The frozen soil
// holds S_c = 0.93, above the band, and the thawed soil none: the temperature gradient keeps the
// thawed layer fine, and the band the front. With 2 C/m no cell coarsens before t = 0.1 s. Against
// the independent enthalpy reference of contrib/reference at 0.02 m (450 cells: 0.016 C off a run
// at 1800 cells at t = 0.05 s in the thaw, doc/mpm.md).
//
// On the uniform 0.2 m grid the thaw misses the verification bound of 0.15 C until between 0.2
// and 0.5 s (0.49 C at 0.05 s against this reference: the thawed layer is 2.4 cells thick).
// Checked: the uniform grid at the same time step more than 0.15 C off at 0.05 s, so that the
// refinement is what meets the bound; on the refined grid every point within 0.15 C of the
// reference at t = 0.05 s and within 0.05 C at 0.1 s (0.052 and 0.023 C here; the uniform
// 0.05 m column is 0.034 and 0.023 C off the 900-cell reference), the front (S_l = 1/2) within
// one point spacing of the finest cells (0.025 m), and fewer cells than the grid refined
// everywhere (720).
// Broken twice: with one level only (0.1 m cells) the error is 0.158 C and the front 0.028 m
// ahead at t = 0.05 s; with a gradient threshold of 10 C/m the thawed cells coarsen and their
// points merge, and the error at 0.1 s is 0.125 C. The test fails in both.
#include <freezing_column.h>
#include <frost_tests.h>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using Indicator = frost::mpm::AdaptiveRefinementParameters::Indicator;
  freezing_column::Case c;
  c.initial_temperature = "-5";
  c.reference_T0        = -5;
  c.top                 = "5";
  c.top_value           = [](double) { return 5.0; };
  c.dt                  = 2.5e-5;
  c.reference_cells     = 450;

  const auto uniform = freezing_column::run(c, {0.05});
  frost_tests::check(uniform[0].max_error > 0.15,
                     "t = 5.0e-02 s, uniform 0.2 m cells: some point more than 0.15 C off");

  c.adaptive.indicators = {Indicator::ice_saturation_band, Indicator::temperature_gradient};
  c.adaptive.ice_saturation_band  = {{0.05, 0.9}};
  c.adaptive.temperature_gradient = 2;
  c.adaptive.maximum_level        = 2;
  c.adaptive.interval             = 10;
  c.adaptive.merge_points         = true;
  for (const auto &s : freezing_column::run(c, {0.05, 0.1}))
  {
    const std::string at    = "t = " + frost_tests::sig(s.time, 2) + " s: ";
    const bool        early = s.time < 0.075;
    frost_tests::check(s.max_error < (early ? 0.15 : 0.05),
                       at + "every point within " + (early ? "0.15" : "0.05") +
                           " C of the reference");
    frost_tests::check(std::abs(s.front - s.front_ref) < 0.025,
                       at + "the front within 0.025 m of the reference's");
    frost_tests::check(s.cells > 45 && s.cells < 720,
                       at + "the grid refined, with fewer cells than refined everywhere");
  }
  return frost_tests::finish();
}
