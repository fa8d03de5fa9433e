// Objectivity: rotating the whole RVE (cell, grains, velocities) by a rigid rotation Q rotates the
// Love-Weber stress (and the current forces) to Q sigma Q^T and leaves sigma_v and sigma_d
// unchanged; a cell rotated by the velocity gradient of a spin (Eq. 52) does the same to first
// order.
#include <frost/dem/packing.h>
#include <frost/dem/rve.h>

#include <frost_tests.h>

#include "dem_test_tools.h"

using namespace frost::dem;

int
main()
{
  RveState state = dem_test::compacted_packing(80, 3);
  {
    // A sheared state with deviatoric stress.
    Rve shear(state);
    shear.apply(Mat2{0, 4e-3, 0, 0}, 0.0, {400, 200});
    state = shear.state();
  }

  const double angle = 0.7;
  const Mat2   Q{std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle)};
  RveState     rotated = state;
  rotated.cell         = Q * state.cell;
  rotated.list_cell    = Q * state.list_cell;
  for (std::size_t k = 0; k < state.grains.size(); ++k)
  {
    const Vec2 v         = Q * Vec2{state.grains.vx[k], state.grains.vy[k]};
    rotated.grains.vx[k] = v.x;
    rotated.grains.vy[k] = v.y;
    // The forces of the current configuration rotate with it (torques do not change).
    const Vec2 f         = Q * Vec2{state.grains.fx[k], state.grains.fy[k]};
    rotated.grains.fx[k] = f.x;
    rotated.grains.fy[k] = f.y;
  }
  rotated.stress = Q * state.stress * Q.transpose();
  Rve a(state), b(rotated);
  for (int k = 0; k < 20; ++k)
  {
    a.step(Mat2{});
    b.step(Mat2{});
  }
  const RveResult ra = a.result(), rb = b.result();
  const Mat2      expected = Q * ra.stress * Q.transpose();
  const double    scale    = std::abs(ra.mean_stress);
  frost_tests::check(ra.deviatoric_stress > 0.05 * scale,
                     "the sheared RVE carries deviatoric stress");
  frost_tests::check_close("rotated sigma_xx", rb.stress.xx, expected.xx, 1e-9, scale);
  frost_tests::check_close("rotated sigma_xy", rb.stress.xy, expected.xy, 1e-9, scale);
  frost_tests::check_close("rotated sigma_yy", rb.stress.yy, expected.yy, 1e-9, scale);
  frost_tests::check_close("sigma_v invariant", rb.mean_stress, ra.mean_stress, 1e-9);
  frost_tests::check_close("sigma_d invariant", rb.deviatoric_stress, ra.deviatoric_stress, 1e-9);
  return frost_tests::finish();
}
