// Stress and strain invariants of Eqs. 54-57 against hand-computed values, and their invariance
// under a rotation of the tensor.
#include <frost/dem/tensor2.h>

#include <frost_tests.h>

using namespace frost::dem;

int
main()
{
  const Mat2 sigma{-3e5, 4e4, 4e4, -1e5};
  // sigma_v = tr / 2 = -2e5; s = [[-1e5, 4e4], [4e4, 1e5]]; sigma_d = sqrt(s:s / 2).
  frost_tests::check_close("sigma_v (Eq. 54)", mean_stress(sigma), -2e5, 1e-14);
  frost_tests::check_close("sigma_d (Eq. 55)",
                           deviatoric_stress(sigma),
                           std::sqrt(0.5 * (2 * 1e10 + 2 * 1.6e9)),
                           1e-14);
  const Mat2 eps{0.01, 0.002, 0.002, -0.004};
  // eps_v = 0.006; e = [[0.007, 0.002], [0.002, -0.007]]; eps_d = sqrt(2 e:e).
  frost_tests::check_close("eps_v (Eq. 56)", volumetric_strain(eps), 0.006, 1e-14);
  frost_tests::check_close("eps_d (Eq. 57)",
                           deviatoric_strain(eps),
                           std::sqrt(2 * (2 * 0.007 * 0.007 + 2 * 0.002 * 0.002)),
                           1e-14);
  // A pure shear eps_xy = 1e-3 has eps_d = 2 eps_xy, the engineering shear strain.
  frost_tests::check_close("eps_d of pure shear",
                           deviatoric_strain(Mat2{0, 1e-3, 1e-3, 0}),
                           2e-3,
                           1e-14);
  const double a = 0.4;
  const Mat2   Q{std::cos(a), -std::sin(a), std::sin(a), std::cos(a)};
  const Mat2   rotated = Q * sigma * Q.transpose();
  frost_tests::check_close("sigma_d invariant under rotation",
                           deviatoric_stress(rotated),
                           deviatoric_stress(sigma),
                           1e-12);
  frost_tests::check_close("spectral norm of a rotation", spectral_norm(Q), 1.0, 1e-14);
  return frost_tests::finish();
}
