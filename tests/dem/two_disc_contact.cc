// Two discs: normal force k_n overlap with k_n = E_c r_harmonic (Eq. 42), incremental tangential
// force -k_t v_t dt with k_t = nu_c k_n (Eq. 43), capped at mu f_n (Eq. 44); Newton's third law and
// the torques r f_t.
#include <frost/dem/contact_force.h>
#include <frost/dem/neighbor_search.h>

#include <frost_tests.h>

#include "dem_test_tools.h"

using namespace frost::dem;

int
main()
{
  const ContactParameters p  = dem_test::plain_parameters();
  const double            ra = 4e-3, rb = 6e-3, overlap = 1e-5;
  const double            r_h = 2 * ra * rb / (ra + rb), kn = p.bond_law.E_c0 * r_h,
               kt = p.stiffness_ratio * kn;
  // The pair along a direction at 30 degrees, to test the frame, in a large cell.
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6), dist = ra + rb - overlap;
  RveState     state = dem_test::make_state(Mat2{0.2, 0, 0, 0.2},
                                        {{0.1, 0.1}, {0.1 + dist * c, 0.1 + dist * s}},
                                        {ra, rb},
                                        p);

  NeighborSearch search;
  search.rebuild(state);
  frost_tests::check(state.pairs.size() == 1, "one candidate pair");
  const ContactLaw law = ContactLaw::at_saturation(p, 0.0);
  BondCounters     events;
  const double     dt = 1e-6;

  auto forces = [&]()
  {
    for (auto *v : {&state.grains.fx, &state.grains.fy, &state.grains.torque})
      std::fill(v->begin(), v->end(), 0.0);
    compute_contact_forces(state, law, Mat2{}, dt, events);
  };

  forces();
  const Grains &g = state.grains;
  frost_tests::check_close("normal force on b along n, x", g.fx[1], kn * overlap * c, 1e-10);
  frost_tests::check_close("normal force on b along n, y", g.fy[1], kn * overlap * s, 1e-10);
  frost_tests::check_close("Newton's third law", g.fx[0] + g.fx[1], 0.0, 1e-12, kn * overlap);

  // Tangential: b slides along t = (-s, c) at v; after one step f_t = -k_t v dt.
  const double v     = 1e-3;
  state.grains.vx[1] = -s * v;
  state.grains.vy[1] = c * v;
  state.pairs[0].ft  = 0;
  forces();
  frost_tests::check_close("tangential force -k_t v dt", state.pairs[0].ft, -kt * v * dt, 1e-10);
  frost_tests::check_close("torque on a is -r_a f_t", g.torque[0], ra * kt * v * dt, 1e-10);
  frost_tests::check_close("torque on b is -r_b f_t", g.torque[1], rb * kt * v * dt, 1e-10);

  // Rolling without slip: the contact points move together, no tangential force.
  state.grains.vx[1] = state.grains.vy[1] = 0;
  state.grains.omega[0]                   = 0.5;
  state.grains.omega[1]                   = -0.5 * ra / rb;
  state.pairs[0].ft                       = 0;
  forces();
  frost_tests::check_close("rolling: no tangential force",
                           state.pairs[0].ft,
                           0.0,
                           1e-12,
                           kt * v * dt);
  state.grains.omega[0] = state.grains.omega[1] = 0;

  // Coulomb: sliding fast enough, |f_t| stops at mu f_n.
  state.grains.vx[1] = -s * 100;
  state.grains.vy[1] = c * 100;
  for (int k = 0; k < 3; ++k)
    forces();
  frost_tests::check_close("Coulomb cap |f_t| = mu f_n",
                           std::abs(state.pairs[0].ft),
                           p.friction * kn * overlap,
                           1e-12);

  // Separated grains carry no force and release the tangential spring.
  state.grains.sx[1] += 2 * overlap / 0.2 * c;
  state.grains.sy[1] += 2 * overlap / 0.2 * s;
  forces();
  frost_tests::check(g.fx[1] == 0 && g.fy[1] == 0 && state.pairs[0].ft == 0,
                     "no force once the discs separate");
  return frost_tests::finish();
}
