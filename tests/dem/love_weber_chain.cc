// A periodic chain of equal discs along x, each overlapping its neighbours by delta, the last one
// touching the first across the periodic boundary: every contact carries k_n delta, every grain is
// in equilibrium, and the Love-Weber stress (Eq. 53) is sigma_xx = -k_n delta / (H_y t). An affine
// stretch by eps_xx changes the overlap to 2r - (2r - delta)(1 + eps) and the stress accordingly.
#include <frost/dem/rve.h>

#include <frost_tests.h>

#include "dem_test_tools.h"

using namespace frost::dem;

int
main()
{
  ContactParameters p   = dem_test::plain_parameters();
  p.thickness           = 0.1;
  const unsigned int  n = 8;
  const double        r = 5e-3, delta = 2e-5, spacing = 2 * r - delta, Lx = n * spacing, Ly = 0.05;
  std::vector<Vec2>   x;
  std::vector<double> radii(n, r);
  for (unsigned int k = 0; k < n; ++k)
    x.push_back({(k + 0.5) * spacing, 0.5 * Ly});
  Rve rve(dem_test::make_state(Mat2{Lx, 0, 0, Ly}, x, radii, p));

  const double kn = p.bond_law.E_c0 * r;
  rve.step(Mat2{});
  RveResult res = rve.result();
  frost_tests::check(res.n_contacts == n, "n contacts, one across the periodic boundary");
  frost_tests::check_close("sigma_xx", res.stress.xx, -kn * delta / (Ly * p.thickness), 1e-9);
  frost_tests::check_close("sigma_yy", res.stress.yy, 0.0, 1e-9, kn * delta / (Ly * p.thickness));
  double max_net = 0;
  for (unsigned int k = 0; k < n; ++k)
    max_net = std::max(max_net, std::hypot(rve.state().grains.fx[k], rve.state().grains.fy[k]));
  frost_tests::check(max_net < 1e-9 * kn * delta,
                     "every grain in equilibrium: the boundary contact equals the interior ones");

  // Affine stretch: eps = 5e-4 applied over 10 DEM steps (the chain stays uniform).
  const double eps = 5e-4;
  res              = rve.apply(Mat2{eps, 0, 0, 0}, 0.0, {10, 0});
  rve.step(Mat2{}); // stress of the final configuration
  res                    = rve.result();
  const double Lx_new    = rve.state().cell.xx;
  const double delta_new = 2 * r - Lx_new / n;
  frost_tests::check_close("stretched cell length (Eq. 52, 10 steps)",
                           Lx_new,
                           Lx * std::pow(1 + eps / 10, 10),
                           1e-12);
  frost_tests::check_close("sigma_xx after stretch",
                           res.stress.xx,
                           -kn * delta_new / (Ly * p.thickness),
                           1e-8);
  return frost_tests::finish();
}
