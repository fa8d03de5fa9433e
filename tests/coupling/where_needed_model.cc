// The model 'DEM RVE where needed' on its own (issue 18), with an equilibrated 60-grain packing:
// - a point without its RVE follows the continuum law: its stress increment is C e of the
//   packing's measured tangent C for a strain increment e (and a rigid spin only rotates its
//   stress, the Jaumann terms);
// - a point is promoted when its accumulated strain passes the threshold, and not before; a point
//   within the neighbourhood distance of a firing point is promoted with it, one further away is
//   not; promotion is one-way (the criterion stops firing, the RVE stays);
// - the stress jump at promotion after a small-strain history (strains of 1e-4: compression,
//   shear, expansion) is at most a quarter of the stress change the history caused: the promoted
//   RVE, driven through the point's history, carries the stress the continuum law predicted to
//   that accuracy;
// - the pool holds only the promoted RVEs.
#include <frost/coupling/rve_pool.h>
#include <frost/coupling/rve_where_needed.h>
#include <frost/dem/packing.h>
#include <frost/dem/rve.h>

#include <deal.II/base/mpi.h>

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
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);

  dem::RveState packing = dem_test::compacted_packing(60, 4);
  dem::equilibrate_isotropically(packing, 1e5, 1e-4, 2.5e7);
  physics::PromotionParameters where;
  where.criteria      = {physics::PromotionParameters::Criterion::strain};
  where.strain        = 5e-5;
  where.neighbourhood = 0.5;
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

  // Points 0-2 take the histories; 3 lies 0.3 m from point 0 and 4 0.8 m away; both are at rest.
  Points p;
  p.add(0, 0, 0);
  p.add(1, 5, 0);
  p.add(2, 10, 0);
  p.add(3, 0.3, 0);
  p.add(4, 0.8, 0);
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
  model.update_stresses(p.ids, p.inc, p.stress, p.history);
  {
    const double expect_0[3] = {-C[0][1] * e, -C[1][1] * e, -C[2][1] * e};
    const double expect_2[3] = {(C[0][0] + C[0][1]) * e,
                                (C[1][0] + C[1][1]) * e,
                                (C[2][0] + C[2][1]) * e};
    const double expect_1[3] = {C[0][2] * 0.5 * e, C[1][2] * 0.5 * e, C[2][2] * 0.5 * e};
    double       worst       = 0;
    for (unsigned int c = 0; c < 3; ++c)
    {
      const unsigned int i = c == 2 ? 0 : c, j = c == 2 ? 1 : c;
      worst = std::max(worst, std::abs(p.stress[0][i][j] - s0[0][i][j] - expect_0[c]));
      worst = std::max(worst, std::abs(p.stress[2][i][j] - s0[2][i][j] - expect_2[c]));
      // The spin of the shear adds (W s - s W), zero for an isotropic start, of order e |s - p I|.
      worst = std::max(worst,
                       std::abs(p.stress[1][i][j] - s0[1][i][j] - expect_1[c]) -
                           2 * e * norm(dealii::deviator(s0[1])));
    }
    frost_tests::check(worst <= 1e-9 * C[1][1] * e,
                       "a point without its RVE follows C e of its packing's tangent (largest "
                       "deviation " +
                           frost_tests::sig(worst, 3) + " Pa)");
  }

  // 99 more such increments: strains of 1e-4, past the threshold 5e-5 at about the 50th.
  std::vector<unsigned int> promoted_at(5, 0);
  for (unsigned int step = 2; step <= 100; ++step)
  {
    const auto before = p.stress;
    model.update_stresses(p.ids, p.inc, p.stress, p.history);
    for (unsigned int k = 0; k < 5; ++k)
      if (p.history[k].rve != 0 && promoted_at[k] == 0)
        promoted_at[k] = step;
    (void)before;
  }
  for (unsigned int k = 0; k < 3; ++k)
    std::printf("point %u promoted at step %u\n", k, promoted_at[k]);
  const bool by_strain = promoted_at[0] >= 49 && promoted_at[0] <= 51 && promoted_at[2] > 0 &&
                         promoted_at[2] < promoted_at[0] && promoted_at[1] > promoted_at[0];
  frost_tests::check(by_strain,
                     "points are promoted when their accumulated strain passes 5e-5 (the "
                     "expansion first, then the compression, then the shear), and not before");
  frost_tests::check(promoted_at[3] == promoted_at[0] && promoted_at[4] == 0,
                     "the point 0.3 m from a promoted point is promoted with it, the one 0.8 m "
                     "away is not (neighbourhood 0.5 m)");
  frost_tests::check(model.rve_pool().size() == 4,
                     "the pool holds the 4 promoted RVEs only (of 5 points)");

  // The stress jump at promotion, against the stress change of the history.
  const auto  &st = model.statistics();
  const double change =
      std::min({norm(p.stress[0] - s0[0]), norm(p.stress[1] - s0[1]), norm(p.stress[2] - s0[2])});
  std::printf("stress jump at promotion: mean %.0f Pa, largest %.0f Pa; smallest stress change "
              "of a history %.0f Pa\n",
              st.mean_jump,
              st.max_jump,
              change);
  frost_tests::check(st.promoted == 4 && st.max_jump > 0 && st.max_jump <= 0.25 * change,
                     "the stress jump at promotion is at most a quarter of the stress change of "
                     "the small-strain history");

  // One-way: the history is undone (no criterion fires any more), the RVEs stay.
  for (auto &h : p.history)
    if (h.rve != 0)
      h.deformation = dealii::Tensor<2, 2>();
  p.clear_increments();
  model.update_stresses(p.ids, p.inc, p.stress, p.history);
  frost_tests::check(p.history[0].rve == 1 && p.history[3].rve == 1 && model.rve_pool().size() == 4,
                     "promotion is one-way: a point whose criterion stops firing keeps its RVE");
  return frost_tests::finish();
}
