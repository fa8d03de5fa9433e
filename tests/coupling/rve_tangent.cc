// The elastic tangent of a DEM RVE within one increment (issue 18, item 1: the continuum law of a
// point without an RVE starts from the tangent of the packing its RVE would start from). Measured
// on a compacted 40-grain packing:
// - C_11 is exactly the p-wave modulus the pool measures for the critical time step;
// - the tangent is a stable material's: its symmetric part is positive definite.
// The packing is only roughly isotropic (C_00 and C_11 differ by 5%), and within one increment the
// shear coupling terms are not symmetric: neither is asserted.
#include <frost/coupling/rve_pool.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <dem_test_tools.h>
#include <frost_tests.h>

using namespace frost;

namespace
{
  /// Whether the symmetric part of @p C is positive definite (leading principal minors).
  bool
  positive_definite(const double (&C)[3][3])
  {
    double S[3][3];
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < 3; ++j)
        S[i][j] = 0.5 * (C[i][j] + C[j][i]);
    const double m1 = S[0][0];
    const double m2 = S[0][0] * S[1][1] - S[0][1] * S[1][0];
    const double m3 = S[0][0] * (S[1][1] * S[2][2] - S[1][2] * S[2][1]) -
                      S[0][1] * (S[1][0] * S[2][2] - S[1][2] * S[2][0]) +
                      S[0][2] * (S[1][0] * S[2][1] - S[1][1] * S[2][0]);
    return m1 > 0 && m2 > 0 && m3 > 0;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const dem::RveState                      packing = dem_test::compacted_packing(40, 7);
  const dem::IncrementControl              control{20, 0};
  coupling::RvePool                        unfrozen({packing}, control, 1.5e-5, 0, MPI_COMM_SELF);

  const auto soft = unfrozen.measure_tangent(packing, 1e-6, false);
  {
    const auto &t    = soft;
    const char *name = "unfrozen";
    std::printf("%s: C = [%.3e %.3e %.3e; %.3e %.3e %.3e; %.3e %.3e %.3e] Pa\n",
                name,
                t.C[0][0],
                t.C[0][1],
                t.C[0][2],
                t.C[1][0],
                t.C[1][1],
                t.C[1][2],
                t.C[2][0],
                t.C[2][1],
                t.C[2][2]);
    frost_tests::check(positive_definite(t.C),
                       std::string(name) + ": the symmetric part of the tangent is positive "
                                           "definite");
  }
  frost_tests::check(soft.C[1][1] == unfrozen.measured_increment_modulus(),
                     "unfrozen C_11 is exactly the pool's p-wave measurement");
  return frost_tests::finish();
}
