// Freezing under constant confining pressure (Eq. 45): ice enlarges the grains by
// r^2 / r_0^2 = (1 - phi_0 + (phi_0 + eps_v) S_c) / (1 - phi_0), so a packing that keeps its
// structure and its solid fraction 1 - phi_0 expands by eps_v = phi_0 S_c / (1 - phi_0 - S_c)
// (frost heave of the RVE). Bonds form as the ice appears and all melt when it is gone.
#include <frost/dem/rve.h>

#include <algorithm>
#include <frost_tests.h>

#include "dem_test_tools.h"

using namespace frost::dem;

int
main()
{
  RveState state = dem_test::compacted_packing(
      80,
      5,
      [](ContactParameters &c)
      {
        c.bond_law.dE_c_max = 0; // keep the stiffness: the heave then follows geometry alone
        c.bond_law.C_n0 = c.bond_law.C_t0 = 1e5;
        c.bond_law.dC_n_max = c.bond_law.dC_t_max = 1e7;
      });
  const double phi0 = state.initial_porosity, p = 1e5;
  Rve          rve(state);

  auto hold = [&](const double S)
  {
    RveResult r = rve.result();
    for (int it = 0; it < 400; ++it)
    {
      const double ex = std::clamp(-0.5 * (r.stress.xx + p) / 2e7, -2e-3, 2e-3);
      const double ey = std::clamp(-0.5 * (r.stress.yy + p) / 2e7, -2e-3, 2e-3);
      r               = rve.apply(Mat2{ex, 0, 0, ey}, S, {20, 20});
    }
    return r;
  };
  RveResult r = rve.result();
  for (int k = 1; k <= 20; ++k)
    r = hold(0.3 * k / 20);
  const double eps_v = std::abs(rve.deformation_gradient().determinant()) - 1;
  frost_tests::check_close("pressure held", -r.mean_stress, p, 0.02);
  frost_tests::check_close("heave eps_v at S_c = 0.3", eps_v, phi0 * 0.3 / (1 - phi0 - 0.3), 0.05);
  frost_tests::check(r.n_bonds > 0 && r.bonds.formed > 0, "bonds formed while freezing");
  const auto bonds_frozen = r.n_bonds;

  r = rve.apply(Mat2{}, 0.0, {20, 20});
  frost_tests::check(r.n_bonds == 0 && r.bonds.melted == bonds_frozen,
                     "all intact bonds melt when S_c returns to 0");
  return frost_tests::finish();
}
