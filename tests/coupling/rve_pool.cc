// The DEM RVE effective-stress model: a material point's RVE, driven through the batched
// interface with velocity-gradient and temperature increments, returns exactly (bitwise) the stress
// of the same RVE driven directly with grad u = dt grad v - beta_s dT I (Eq. 51); points start from
// the packing's stress; each point keeps its own history; the result does not depend on the number
// of threads.
#include <frost/coupling/rve_pool.h>

#include <deal.II/base/mpi.h>

#include <cstdio>
#include <dem_test_tools.h>
#include <frost_tests.h>
#include <tbb/global_control.h>
#include <vector>

using namespace frost;

namespace
{
  /// Stresses of points 3 and 8 after five increments, through the pool.
  std::vector<dealii::SymmetricTensor<2, 2>>
  run_pool(const dem::RveState &packing, const double beta_s, dem::IncrementControl control)
  {
    coupling::RvePool                     pool({packing}, control, beta_s, 23.53e6, MPI_COMM_SELF);
    const std::vector<unsigned long long> ids = {3, 8};
    std::vector<dealii::SymmetricTensor<2, 2>> stresses(2), history;
    pool.initial_stresses(ids, stresses);
    for (int k = 0; k < 5; ++k)
    {
      std::vector<physics::StressIncrement<2>> increments(2);
      for (unsigned int p = 0; p < 2; ++p)
      {
        auto &L                             = increments[p].velocity_gradient_increment;
        L[0][0]                             = -1e-5 * (k + 1) * (p + 1);
        L[1][1]                             = 2e-5 * p;
        L[0][1]                             = 3e-6 * k;
        increments[p].temperature_increment = 0.5 * k;
        increments[p].ice_saturation        = 0;
      }
      pool.update_stresses(ids, increments, stresses);
      history.insert(history.end(), stresses.begin(), stresses.end());
    }
    return history;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, dealii::numbers::invalid_unsigned_int);
  dem::RveState                            packing = dem_test::compacted_packing(40, 7);
  const double                             beta_s  = 1.5e-5;
  const dem::IncrementControl              control{3, 2};

  const auto pooled = run_pool(packing, beta_s, control);

  // The same increments, driven directly.
  bool   same    = true;
  double largest = 0;
  for (unsigned int p = 0; p < 2; ++p)
  {
    dem::Rve rve(packing);
    for (int k = 0; k < 5; ++k)
    {
      const double    e_T = beta_s * 0.5 * k;
      const dem::Mat2 grad_u{-1e-5 * (k + 1) * (p + 1) - e_T, 3e-6 * k, 0.0, 2e-5 * p - e_T};
      const auto      r = rve.apply(grad_u, 0, control);
      const auto     &s = pooled[2 * k + p];
      same &= s[0][0] == r.stress.xx && s[1][1] == r.stress.yy &&
              s[0][1] == 0.5 * (r.stress.xy + r.stress.yx);
      largest = std::max(largest, std::abs(r.stress.xx));
    }
  }
  frost_tests::check(same, "the pooled RVEs return bitwise the stresses of RVEs driven directly");
  frost_tests::check(largest > 1e4, "the increments load the RVEs (|sigma_xx| above 10 kPa)");
  frost_tests::check(pooled[8][0][0] != pooled[9][0][0],
                     "two points with different histories have different stresses");

  {
    coupling::RvePool pool({packing}, control, beta_s, 23.53e6, MPI_COMM_SELF);
    std::vector<dealii::SymmetricTensor<2, 2>> s;
    pool.initial_stresses({1}, s);
    const dem::Mat2 expected = dem::Rve(packing).stress();
    frost_tests::check(s[0][0][0] == expected.xx && s[0][1][1] == expected.yy &&
                           expected.xx < -5e4 && expected.yy < -5e4,
                       "a point starts from its packing's stress (about -100 kPa)");
  }

  {
    // Two packings: point id k starts from packing k mod 2.
    const dem::RveState                        other = dem_test::compacted_packing(40, 11);
    coupling::RvePool                          pool(std::vector<dem::RveState>{packing, other},
                           control,
                           beta_s,
                           23.53e6,
                           MPI_COMM_SELF);
    std::vector<dealii::SymmetricTensor<2, 2>> s;
    pool.initial_stresses({4, 7}, s);
    const dem::Mat2 a = dem::Rve(packing).stress(), b = dem::Rve(other).stress();
    frost_tests::check(s[0][0][0] == a.xx && s[1][0][0] == b.xx && a.xx != b.xx,
                       "with two packings, even ids start from the first, odd ids from the second");
  }

  {
    // With phase change the p-wave modulus includes the frozen RVE. Eq. 49 with Phi(1) = 1 raises
    // every contact stiffness from E_c0 to E_c0 + Delta E_c^max, so the stiffness within one
    // increment grows by that ratio; the bonds add only the pairs within the gap tolerance.
    dem::RveState table_3                = packing; // Table 3: Delta E_c^max = 3 GPa
    table_3.parameters.bond_law.dE_c_max = 3e9;
    const dem::IncrementControl one_step{1, 0};
    coupling::RvePool           unfrozen({table_3}, one_step, beta_s, 0, MPI_COMM_SELF);
    coupling::RvePool           frozen({table_3},
                             one_step,
                             beta_s,
                             0,
                             MPI_COMM_SELF,
                             {},
                             coupling::RvePool::default_rebalance_interval,
                             true);
    const auto                 &law      = table_3.parameters.bond_law;
    const double                expected = (law.E_c0 + law.dE_c_max) / law.E_c0;
    const double                ratio =
        frozen.measured_increment_modulus() / unfrozen.measured_increment_modulus();
    std::printf("frozen / unfrozen stiffness within one increment: %.3f (E_c ratio %.3f)\n",
                ratio,
                expected);
    frost_tests::check(std::abs(ratio / expected - 1) <= 0.02,
                       "the frozen RVE is stiffer by the ratio of the contact moduli (2%)");
  }

  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const auto          serial = run_pool(packing, beta_s, control);
    bool                equal  = serial.size() == pooled.size();
    for (std::size_t k = 0; equal && k < serial.size(); ++k)
      equal = serial[k] == pooled[k];
    frost_tests::check(equal, "one thread gives bitwise the stresses of all threads");
  }
  return frost_tests::finish();
}
