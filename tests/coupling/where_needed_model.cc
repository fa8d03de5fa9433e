// The model 'DEM RVE where needed' on its own (issue 18), with an equilibrated 60-grain packing:
// - a point without its RVE follows the continuum law: its stress increment is C e of the
//   packing's measured tangent C for a strain increment e (the shear softening off, as by
//   default; and a rigid spin only rotates its stress, the Jaumann terms);
// - a point is promoted when its accumulated strain passes the threshold, and not before; a point
//   within the neighbourhood distance of a firing point is promoted with it, one further away is
//   not; promotion is one-way (the criterion stops firing, the RVE stays);
// - the ice of Eq. 45 compresses a point at a fixed strain: its stress changes by h dS_c, h the
//   packing's measured ice stress per unit S_c (negative: compression);
// - a point is promoted when its S_c passes the threshold (0.0155, S_c rising by 1e-3 per step);
// - the stress jump at promotion after a small-strain history (strains of 1e-4: compression,
//   shear, expansion) or a small ice history (S_c = 0.016) is at most a quarter of the stress
//   change the history caused: the promoted RVE, driven through the point's history, carries the
//   stress the continuum law predicted to that accuracy;
// - the pool holds only the promoted RVEs;
// - the continuum law's shear softening (a hyperbolic law measured on the packing) brings it
//   at least twice as close to the packing's own stress in pure shear of 5e-4 and 2e-3 as the
//   linear law of the tangent.
#include <frost/coupling/rve_pool.h>
#include <frost/coupling/rve_where_needed.h>
#include <frost/dem/packing.h>
#include <frost/dem/rve.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <dem_test_tools.h>
#include <frost_tests.h>
#include <memory>

using namespace frost;

namespace
{
  struct Points
  {
    std::vector<unsigned long long>            ids;
    std::vector<physics::StressIncrement<2>>   inc;
    std::vector<dealii::SymmetricTensor<2, 2>> stress;
    std::vector<physics::PointHistory<2>>      history;

    void
    add(const unsigned long long id, const double x, const double y)
    {
      ids.push_back(id);
      inc.emplace_back();
      inc.back().position    = dealii::Point<2>(x, y);
      inc.back().temperature = 1;
      stress.emplace_back();
      history.emplace_back();
    }

    void
    clear_increments()
    {
      for (auto &i : inc)
      {
        i.velocity_gradient_increment = dealii::Tensor<2, 2>();
        i.temperature_increment       = 0;
      }
    }
  };

  double
  norm(const dealii::SymmetricTensor<2, 2> &s)
  {
    return std::sqrt(s * s);
  }

  /// Adds the hyperbolic law's shear softening at the strain @p e (xx, yy, xy) from zero, as
  /// doc/coupling.md states it: -2 G_0 (gamma / gamma_r) / (1 + gamma / gamma_r) e_dev with
  /// gamma = sqrt(e_dev : e_dev / 2).
  void
  add_softening(const coupling::RveWhereNeeded::ShearSoftening &soft,
                const std::array<double, 3>                    &e,
                double                                         *stress)
  {
    const double mean   = 0.5 * (e[0] + e[1]);
    const double dev[3] = {e[0] - mean, e[1] - mean, e[2]};
    const double gamma = std::sqrt(0.5 * (dev[0] * dev[0] + dev[1] * dev[1] + 2 * dev[2] * dev[2]));
    const double x     = gamma / soft.gamma_r;
    for (unsigned int c = 0; c < 3; ++c)
      stress[c] -= soft.two_G0 * x / (1 + x) * dev[c];
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  dem::RveState packing = dem_test::compacted_packing(60, 4);
  dem::equilibrate_isotropically(packing, 1e5, 1e-4, 2.5e7);
  physics::PromotionParameters where;
  where.criteria       = {physics::PromotionParameters::Criterion::strain,
                          physics::PromotionParameters::Criterion::ice_saturation};
  where.strain         = 5e-5;
  where.ice_saturation = 0.0155;
  where.neighbourhood  = 0.5;
  dem::IncrementControl control;
  auto pool = std::make_unique<coupling::RvePool>(std::vector<dem::RveState>{packing},
                                                  control,
                                                  0.0,
                                                  2.5e7,
                                                  MPI_COMM_SELF);
  coupling::RveWhereNeeded model(std::move(pool), where);
  const auto              &C = model.tangent(0).C;
  std::printf(
      "tangent (slow loading, 100 DEM steps), MPa: C_11 %.1f C_22 %.1f C_12 %.1f C_33 %.1f\n",
      C[0][0] / 1e6,
      C[1][1] / 1e6,
      0.5 * (C[0][1] + C[1][0]) / 1e6,
      C[2][2] / 1e6);

  const auto &h = model.ice_stress(0);
  std::printf("ice stress per unit S_c, MPa: %.2f %.2f %.2f\n", h[0] / 1e6, h[1] / 1e6, h[2] / 1e6);
  frost_tests::check(h[0] < 0 && h[1] < 0, "the ice's stress is compressive in both directions");

  // Points 0-2 take the strain histories; 3 lies 0.3 m from point 0 and 4 0.8 m away; both are
  // at rest; point 5, far away, freezes at a fixed strain.
  const unsigned int n = 6;
  Points             p;
  p.add(0, 0, 0);
  p.add(1, 5, 0);
  p.add(2, 10, 0);
  p.add(3, 0.3, 0);
  p.add(4, 0.8, 0);
  p.add(5, 20, 0);
  // The points start from the packing's stress, as a scene's initial stress balances it.
  const dem::Mat2 packing_stress = dem::Rve(packing).stress();
  for (auto &s : p.stress)
  {
    s[0][0] = packing_stress.xx;
    s[1][1] = packing_stress.yy;
    s[0][1] = 0.5 * (packing_stress.xy + packing_stress.yx);
  }
  model.initial_stresses(p.ids, p.inc, p.stress, p.history);
  bool none_at_start = model.rve_pool().size() == 0;
  for (const auto &h : p.history)
    none_at_start = none_at_start && h.rve == 0;
  frost_tests::check(none_at_start, "no point has an RVE at the start (no criterion fires)");
  const auto s0 = p.stress;

  // One small increment of each point: the continuum law.
  p.clear_increments();
  const double e                             = 1e-6;
  p.inc[0].velocity_gradient_increment[1][1] = -e; // compression along y
  p.inc[1].velocity_gradient_increment[0][1] = e;  // simple shear: e_xy = e / 2, spin
  p.inc[2].velocity_gradient_increment[0][0] = e;  // extension along x
  p.inc[2].velocity_gradient_increment[1][1] = e;
  p.inc[5].ice_saturation                    = 1e-3;
  model.update_stresses(p.ids, p.inc, p.stress, p.history);
  {
    double expect_0[3] = {-C[0][1] * e, -C[1][1] * e, -C[2][1] * e};
    double expect_2[3] = {(C[0][0] + C[0][1]) * e,
                          (C[1][0] + C[1][1]) * e,
                          (C[2][0] + C[2][1]) * e};
    double expect_1[3] = {C[0][2] * 0.5 * e, C[1][2] * 0.5 * e, C[2][2] * 0.5 * e};
    // No softening here (gamma_r infinite): these add nothing unless the default changes.
    add_softening(model.softening(0), {0, -e, 0}, expect_0);
    add_softening(model.softening(0), {0, 0, 0.5 * e}, expect_1);
    add_softening(model.softening(0), {e, e, 0}, expect_2);
    double worst = 0;
    for (unsigned int c = 0; c < 3; ++c)
    {
      const unsigned int i = c == 2 ? 0 : c, j = c == 2 ? 1 : c;
      worst = std::max(worst, std::abs(p.stress[0][i][j] - s0[0][i][j] - expect_0[c]));
      worst = std::max(worst, std::abs(p.stress[2][i][j] - s0[2][i][j] - expect_2[c]));
      // The spin of the shear adds (W s - s W), zero for an isotropic start, of order e |s - p I|.
      worst = std::max(worst,
                       std::abs(p.stress[1][i][j] - s0[1][i][j] - expect_1[c]) -
                           2 * e * norm(dealii::deviator(s0[1])));
      worst = std::max(worst, std::abs(p.stress[5][i][j] - s0[5][i][j] - h[c] * 1e-3) / 1e3);
    }
    frost_tests::check(worst <= 1e-9 * C[1][1] * e,
                       "a point without its RVE follows C e + h dS_c of its packing's tangent and "
                       "ice stress (largest "
                       "deviation " +
                           frost_tests::sig(worst, 3) + " Pa)");
  }

  // 99 more such increments: strains of 1e-4, past the threshold 5e-5 at about the 50th; S_c
  // rising to 0.02 and staying.
  std::vector<unsigned int>                  promoted_at(n, 0);
  std::vector<dealii::SymmetricTensor<2, 2>> before_promotion(n), jump(n);
  auto                                       previous = s0;
  for (unsigned int step = 2; step <= 100; ++step)
  {
    const auto before       = p.stress;
    p.inc[5].ice_saturation = std::min(2e-2, 1e-3 * step);
    model.update_stresses(p.ids, p.inc, p.stress, p.history);
    for (unsigned int k = 0; k < n; ++k)
      if (p.history[k].rve != 0 && promoted_at[k] == 0)
      {
        promoted_at[k]      = step;
        before_promotion[k] = before[k];
        // The jump: how far the promotion step's change departs from the continuum law's, which
        // repeats the step before (the same increment).
        jump[k] = (p.stress[k] - before[k]) - (before[k] - previous[k]);
      }
    previous = before;
  }
  for (unsigned int k : {0, 1, 2, 5})
    std::printf("point %u promoted at step %u\n", k, promoted_at[k]);
  const bool by_strain = promoted_at[0] >= 49 && promoted_at[0] <= 51 && promoted_at[2] > 0 &&
                         promoted_at[2] < promoted_at[0] && promoted_at[1] > promoted_at[0];
  frost_tests::check(by_strain,
                     "points are promoted when their accumulated strain passes 5e-5 (the "
                     "expansion first, then the compression, then the shear), and not before");
  frost_tests::check(promoted_at[3] == promoted_at[0] && promoted_at[4] == 0,
                     "the point 0.3 m from a promoted point is promoted with it, the one 0.8 m "
                     "away is not (neighbourhood 0.5 m)");
  frost_tests::check(promoted_at[5] == 16,
                     "the freezing point is promoted when its S_c passes 0.0155 (step 16)");
  frost_tests::check(model.rve_pool().size() == 5,
                     "the pool holds the 5 promoted RVEs only (of 6 points)");

  // The stress jump at promotion, against the stress change of the history.
  const auto &st    = model.statistics();
  double      worst = 0, largest = 0;
  for (unsigned int k : {0, 1, 2, 5})
  {
    std::printf("point %u: stress jump at promotion %.0f Pa after a stress change of %.0f Pa\n",
                k,
                norm(jump[k]),
                norm(before_promotion[k] - s0[k]));
    worst   = std::max(worst, norm(jump[k]) / norm(before_promotion[k] - s0[k]));
    largest = std::max(largest, norm(jump[k]));
  }
  std::printf("the model reports: mean %.0f Pa, largest %.0f Pa\n", st.mean_jump, st.max_jump);
  frost_tests::check(st.promoted == 5 && std::abs(st.max_jump - largest) <= 0.01 * largest + 1,
                     "the model reports the largest stress jump (within 1%: its own measure, "
                     "against the continuum stress of the step)");
  frost_tests::check(worst > 0 && worst <= 0.25,
                     "the stress jump at promotion is at most a quarter of the stress change of "
                     "each small strain or ice history");
  // One-way: the history is undone (no criterion fires any more), the RVEs stay.
  for (auto &history : p.history)
    if (history.rve != 0)
      history.deformation = dealii::Tensor<2, 2>();
  p.clear_increments();
  model.update_stresses(p.ids, p.inc, p.stress, p.history);
  frost_tests::check(p.history[0].rve == 1 && p.history[3].rve == 1 && model.rve_pool().size() == 5,
                     "promotion is one-way: a point whose criterion stops firing keeps its RVE");

  // The shear softening against the packing itself: pure shear (eps_yy = -eps_xx = gamma) of
  // 5e-4 and 2e-3 in 2000 increments, for the continuum law (no criterion fires: S_c stays 0)
  // with and without softening, and for the RVE loaded as slowly (one DEM step per increment,
  // then relaxed). The 420-grain packing of the Sec. 7 examples: the 60 grains above are too few
  // to show the softening (their secant at 1e-3 is within a few percent of the tangent).
  {
    // Table 3's contacts (E_c0 0.6 GPa, Delta E_c^max 3 GPa: the frozen stiffness sets the DEM
    // step, hence how slowly 100 steps load), as examples/freeze_thaw/medium.prm has them.
    dem::RveState big = dem_test::compacted_packing(420,
                                                    1,
                                                    [](dem::ContactParameters &c)
                                                    {
                                                      c.bond_law.dE_c_max = 3e9;
                                                      c.bond_law.C_n0     = 2e5;
                                                      c.bond_law.C_t0     = 2e5;
                                                      c.bond_law.dC_n_max = 5e7;
                                                      c.bond_law.dC_t_max = 5e7;
                                                      c.ice_volume_factor = 0.083;
                                                    });
    dem::equilibrate_isotropically(big, 1e5, 1e-4, 2.353e7);
    const dem::Mat2               big_stress = dem::Rve(big).stress();
    dealii::SymmetricTensor<2, 2> start;
    start[0][0]                        = big_stress.xx;
    start[1][1]                        = big_stress.yy;
    start[0][1]                        = 0.5 * (big_stress.xy + big_stress.yx);
    physics::PromotionParameters never = where;
    never.criteria                     = {physics::PromotionParameters::Criterion::ice_saturation};
    double error[2][2] = {}, closed_form = 0;
    for (const unsigned int soft : {0u, 1u})
    {
      never.softening_strain = soft ? 1e-3 : 0.0;
      coupling::RveWhereNeeded law(
          std::make_unique<coupling::RvePool>(std::vector<dem::RveState>{big},
                                              control,
                                              0.0,
                                              2.353e7,
                                              MPI_COMM_SELF),
          never);
      if (soft)
        std::printf("shear softening of the 420-grain packing: 2G_0 %.2f MPa, gamma_r %.3e "
                    "(measured at %.0e)\n",
                    law.softening(0).two_G0 / 1e6,
                    law.softening(0).gamma_r,
                    never.softening_strain);
      const double gammas[2] = {5e-4, 2e-3};
      for (unsigned int g = 0; g < 2; ++g)
      {
        Points q;
        q.add(0, 0, 0);
        q.stress[0] = start;
        law.initial_stresses(q.ids, q.inc, q.stress, q.history);
        const unsigned int steps = 2000;
        q.clear_increments();
        q.inc[0].velocity_gradient_increment[0][0] = -gammas[g] / steps;
        q.inc[0].velocity_gradient_increment[1][1] = gammas[g] / steps;
        for (unsigned int k = 0; k < steps; ++k)
          law.update_stresses(q.ids, q.inc, q.stress, q.history);
        dem::Rve        rve(big);
        const dem::Mat2 d{-gammas[g] / steps, 0, 0, gammas[g] / steps};
        for (unsigned int k = 0; k < steps; ++k)
          rve.apply(d, 0.0, {1, 0});
        const dem::Mat2 r = rve.apply(dem::Mat2{}, 0.0, {100, 0}).stress;
        // The RVE's own drift over as many steps, taken out.
        dem::Rve                      idle(big);
        const dem::Mat2               i = idle.apply(dem::Mat2{}, 0.0, {steps + 100, 0}).stress;
        dealii::SymmetricTensor<2, 2> dr;
        dr[0][0]      = r.xx - i.xx;
        dr[1][1]      = r.yy - i.yy;
        dr[0][1]      = 0.5 * (r.xy + r.yx - i.xy - i.yx);
        const auto dl = q.stress[0] - start;
        // The law itself: C e plus the softening at the final strain, whatever the steps.
        {
          const auto  &Cb    = law.tangent(0).C;
          const double eg[3] = {-gammas[g], gammas[g], 0};
          double       law_s[3];
          for (unsigned int c = 0; c < 3; ++c)
            law_s[c] = Cb[c][0] * eg[0] + Cb[c][1] * eg[1] + Cb[c][2] * eg[2];
          add_softening(law.softening(0), {eg[0], eg[1], eg[2]}, law_s);
          closed_form = std::max({closed_form,
                                  std::abs(dl[0][0] - law_s[0]) / norm(dl),
                                  std::abs(dl[1][1] - law_s[1]) / norm(dl),
                                  std::abs(dl[0][1] - law_s[2]) / norm(dl)});
        }
        error[soft][g] = norm(dl - dr) / norm(dr);
        std::printf(
            "pure shear %.0e: RVE d(s_yy - s_xx)/2 %.0f Pa, %s law %.0f Pa (error %.1f%%)\n",
            gammas[g],
            0.5 * (dr[1][1] - dr[0][0]),
            soft ? "softened" : "linear",
            0.5 * (dl[1][1] - dl[0][0]),
            100 * error[soft][g]);
      }
    }
    frost_tests::check(closed_form < 1e-9,
                       "after 2000 increments the continuum law's stress is its closed form C e "
                       "- 2 G_0 x / (1 + x) e_dev at the final strain, with and without softening "
                       "(relative deviation " +
                           frost_tests::sig(closed_form, 2) + "; below 1e-9)");
    frost_tests::check(error[1][0] <= 0.5 * error[0][0] && error[1][1] <= 0.5 * error[0][1],
                       "in pure shear of 5e-4 and 2e-3 the softened continuum law is at least "
                       "twice as close to its packing's stress as the linear one");
  }
  return frost_tests::finish();
}
