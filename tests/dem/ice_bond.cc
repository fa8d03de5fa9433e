// Ice bonds: Phi, C_i(S_c), k_i(S_c) (Eqs. 48-50) and the soil-ice radius (Eq. 45) pointwise; a
// bond breaks exactly at its tensile strength C_n r_min^2 and at its shear strength
// mu f_n + C_t r_min^2 (Eqs. 46-47); bonds form between (nearly) touching grains when ice appears
// and melt when it is gone.
#include <frost/dem/contact_force.h>
#include <frost/dem/neighbor_search.h>
#include <frost/dem/rve.h>

#include <frost_tests.h>

#include "dem_test_tools.h"

using namespace frost::dem;

int
main()
{
  // Pointwise laws, with the values of the paper's Table 3 (medium bond).
  IceBondLaw law;
  law.m        = 2;
  law.E_c0     = 0.6e9;
  law.dE_c_max = 3.0e9;
  law.C_n0 = law.C_t0 = 0.2e6;
  law.dC_n_max = law.dC_t_max = 50e6;
  frost_tests::check_close("Phi(0)", law.phi(0.0), 0.0, 0, 0);
  frost_tests::check_close("Phi(0.5) = 1 - 0.75^2", law.phi(0.5), 0.4375, 1e-14);
  frost_tests::check_close("Phi(1)", law.phi(1.0), 1.0, 1e-14);
  frost_tests::check_close("Phi clamps S_c > 1", law.phi(1.5), 1.0, 1e-14);
  frost_tests::check_close("E_c(0.5)", law.youngs_modulus(0.5), 0.6e9 + 3.0e9 * 0.4375, 1e-14);
  frost_tests::check_close("C_n(0.5)", law.normal_strength(0.5), 0.2e6 + 50e6 * 0.4375, 1e-14);
  frost_tests::check_close("C_t(0.25)",
                           law.tangential_strength(0.25),
                           0.2e6 + 50e6 * (1 - std::pow(1 - 0.0625, 2)),
                           1e-14);
  frost_tests::check_close("Eq. 45, S_c = 0", equivalent_radius(2e-3, 0.2, 0.1, 0.0), 2e-3, 1e-14);
  frost_tests::check_close("Eq. 45, S_c = 0.5",
                           equivalent_radius(2e-3, 0.2, 0.1, 0.5),
                           2e-3 * std::sqrt(0.95 / 0.8),
                           1e-14);
  // Only the expansion of the frozen water in the grains (f = 1 - 917 / 1000): the grain area
  // grows by f times the ice volume, f (phi_0 + eps_v) S_c / (1 - phi_0) of the dry area.
  frost_tests::check_close("Eq. 45, S_c = 0.5, f = 0.083",
                           std::pow(equivalent_radius(2e-3, 0.2, 0.1, 0.5, 0.083) / 2e-3, 2) - 1,
                           0.083 * 0.3 * 0.5 / 0.8,
                           1e-12);

  // An RVE's radii after deforming, freezing steps are bitwise Eq. 45 of each grain (the RVE
  // computes the grains' common factor once per update).
  {
    Rve rve(dem_test::compacted_packing(30,
                                        2,
                                        [](ContactParameters &cp)
                                        { cp.ice_volume_factor = 0.083; }));
    rve.apply(Mat2{-3e-3, 1e-3, 0, 2e-3}, 0.4, {20, 0});
    const RveState &st    = rve.state();
    const double    eps_v = std::abs(st.cell.determinant() / st.reference_cell.determinant()) - 1;
    bool            exact = eps_v != 0 && st.ice_saturation == 0.4;
    for (std::size_t k = 0; k < st.grains.size(); ++k)
      exact = exact && st.grains.r[k] == equivalent_radius(st.grains.r0[k],
                                                           st.initial_porosity,
                                                           eps_v,
                                                           st.ice_saturation,
                                                           0.083);
    frost_tests::check(exact,
                       "an RVE's radii after 20 deforming steps to S_c = 0.4 are bitwise "
                       "Eq. 45 of each grain");
  }

  // Two bonded discs in tension.
  ContactParameters p = dem_test::plain_parameters();
  p.bond_law          = law;
  const double ra = 4e-3, rb = 5e-3, r_h = 2 * ra * rb / (ra + rb);
  const double S  = 0.5;
  const double kn = law.youngs_modulus(S) * r_h, Cn = law.normal_strength(S) * ra * ra,
               Ct = law.tangential_strength(S) * ra * ra;
  auto pair_state = [&](const double gap)
  {
    return dem_test::make_state(Mat2{0.1, 0, 0, 0.1},
                                {{0.05, 0.05}, {0.05 + ra + rb + gap, 0.05}},
                                {ra, rb},
                                p);
  };
  const ContactLaw at_S     = ContactLaw::at_saturation(p, S);
  auto             one_step = [&](RveState &st, BondCounters &ev)
  {
    for (auto *v : {&st.grains.fx, &st.grains.fy, &st.grains.torque})
      std::fill(v->begin(), v->end(), 0.0);
    compute_contact_forces(st, at_S, Mat2{}, 1e-7, ev);
  };
  for (const double factor : {0.999, 1.001})
  {
    RveState       st = pair_state(factor * Cn / kn); // tension kn gap = factor Cn
    NeighborSearch search;
    search.rebuild(st);
    st.pairs[0].flags = pair_bonded;
    BondCounters ev;
    one_step(st, ev);
    const bool intact = st.pairs[0].flags & pair_bonded;
    if (factor < 1)
      frost_tests::check(intact && ev.broken_tension == 0 &&
                             std::abs(st.grains.fx[1] + factor * Cn) < 1e-9 * Cn,
                         "tension 0.999 C_n r^2: bond holds and pulls with k_n gap");
    else
      frost_tests::check(!intact && ev.broken_tension == 1 && st.grains.fx[1] == 0 &&
                             (st.pairs[0].flags & pair_broken),
                         "tension 1.001 C_n r^2: bond breaks, contact lost");
  }

  // Shear: a compressed bonded pair with a tangential force just below / above its strength.
  const double overlap = 2e-6, fn = kn * overlap;
  for (const double factor : {0.999, 1.001})
  {
    RveState       st = pair_state(-overlap);
    NeighborSearch search;
    search.rebuild(st);
    st.pairs[0].flags = pair_bonded;
    st.pairs[0].ft    = factor * (p.friction * fn + Ct);
    BondCounters ev;
    one_step(st, ev);
    const bool intact = st.pairs[0].flags & pair_bonded;
    if (factor < 1)
      frost_tests::check(intact && ev.broken_shear == 0,
                         "shear 0.999 (mu f_n + C_t r^2): bond holds");
    else
      frost_tests::check(!intact && ev.broken_shear == 1 &&
                             std::abs(std::abs(st.pairs[0].ft) - p.friction * fn) < 1e-9 * fn,
                         "shear 1.001 (mu f_n + C_t r^2): bond breaks, friction mu f_n remains");
  }

  // Formation and melting through the RVE: a pair with a small gap bonds when ice appears, a
  // pair with a larger gap does not, and both are free when the ice melts.
  {
    ContactParameters q  = p;
    q.bond_gap_tolerance = 0.05;
    RveState st          = dem_test::make_state(Mat2{0.1, 0, 0, 0.1},
                                       {{0.02, 0.05},
                                                 {0.02 + ra + rb + 0.01 * r_h, 0.05},
                                                 {0.07, 0.05},
                                                 {0.07 + ra + rb + 0.2 * r_h, 0.05}},
                                       {ra, rb, ra, rb},
                                       q);
    // No volume change: radii grow by Eq. 45 only through S_c; switch that off here by a
    // porosity of 0 so that the gaps stay as built.
    st.initial_porosity = 0.0;
    Rve rve(st);
    rve.set_ice_saturation(0.5);
    rve.step(Mat2{}); // result() reports the diagnostics of the last DEM step
    RveResult res = rve.result();
    frost_tests::check(res.n_bonds == 1 && res.bonds.formed == 1,
                       "freezing: the pair within the gap tolerance bonds, the other does not");
    frost_tests::check(res.max_overlap < 1e-12, "a bond forms free of force");
    rve.set_ice_saturation(0.0);
    rve.step(Mat2{});
    res = rve.result();
    frost_tests::check(res.n_bonds == 0 && res.bonds.melted == 1, "thawing: the bond melts");
  }
  // A bond broken in tension stays broken while the ice persists, even when its grains leave the
  // neighbour list and come back into contact: a periodic chain of four touching grains is frozen,
  // its cell stretched by 30% at once (every bond breaks, the gaps of 3 mm exceed the 2 mm Verlet
  // skin), then closed to 99% of its length.
  {
    const double r      = 5e-3;
    RveState     st     = dem_test::make_state(Mat2{8 * r, 0, 0, 0.05},
                                       {{r, 0.025}, {3 * r, 0.025}, {5 * r, 0.025}, {7 * r, 0.025}},
                                       {r, r, r, r},
                                       p);
    st.initial_porosity = 0.0;
    Rve frozen(st);
    frozen.set_ice_saturation(0.5);
    frost_tests::check(frozen.result().bonds.formed == 4, "the touching chain bonds on freezing");

    RveState open = frozen.state();
    open.cell.xx *= 1.3;
    Rve stretched(open);
    for (int k = 0; k < 10; ++k)
      stretched.step(Mat2{});
    frost_tests::check(stretched.result().bonds.broken_tension == 4 &&
                           stretched.result().n_contacts == 0,
                       "stretched by 30%: all four bonds break in tension");

    RveState shut = stretched.state();
    shut.cell.xx  = 0.99 * 8 * r;
    Rve             closed(shut);
    const RveResult res = closed.apply(Mat2{}, 0.5, {10, 0});
    frost_tests::check(res.n_contacts == 4, "closed again: the four grains touch");
    frost_tests::check(res.bonds.formed == 4 && res.n_bonds == 0,
                       "a broken bond does not re-form before the ice melts");
  }
  return frost_tests::finish();
}
