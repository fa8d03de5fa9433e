// An undamped, frictionless head-on collision of two discs conserves kinetic energy and momentum:
// after they separate, the energy returns to its initial value (leapfrog, linear spring).
#include <frost/dem/rve.h>

#include <frost_tests.h>

#include "dem_test_tools.h"

using namespace frost::dem;

int
main()
{
  ContactParameters p = dem_test::plain_parameters();
  p.friction          = 0.0;
  p.local_damping     = 0.0;
  p.time_step_safety  = 0.02;
  const double ra = 4e-3, rb = 6e-3;
  RveState     st = dem_test::make_state(Mat2{0.1, 0, 0, 0.1},
                                     {{0.03, 0.05}, {0.03 + ra + rb + 1e-4, 0.0505}},
                                     {ra, rb},
                                     p);
  st.grains.vx[0] = 0.05;
  st.grains.vx[1] = -0.02;
  const double ma = 1 / st.grains.inv_mass[0], mb = 1 / st.grains.inv_mass[1];
  auto         energy = [&](const Grains &g)
  {
    return 0.5 * ma * (g.vx[0] * g.vx[0] + g.vy[0] * g.vy[0]) +
           0.5 * mb * (g.vx[1] * g.vx[1] + g.vy[1] * g.vy[1]);
  };
  const double E0 = energy(st.grains), P0 = ma * st.grains.vx[0] + mb * st.grains.vx[1];
  Rve          rve(st);
  unsigned int steps_in_contact = 0;
  for (unsigned int k = 0; k < 200000; ++k)
  {
    rve.step(Mat2{});
    const bool touching = rve.result().n_contacts > 0;
    steps_in_contact += touching;
    if (!touching && steps_in_contact > 0)
      break;
  }
  const Grains &g = rve.state().grains;
  frost_tests::check(steps_in_contact > 50, "the collision is resolved over many steps");
  frost_tests::check(g.vx[0] < 0 && g.vx[1] > 0, "the discs rebound");
  frost_tests::check_close("kinetic energy after / before", energy(g) / E0, 1.0, 2e-3);
  frost_tests::check_close("momentum x", ma * g.vx[0] + mb * g.vx[1], P0, 1e-12, std::abs(P0));
  return frost_tests::finish();
}
