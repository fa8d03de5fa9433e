// How far the continuum law of 'DEM RVE where needed' (issue 18, doc/coupling.md) is from the
// packing it stands for, along strain histories, and how well a promotion's drive reproduces a
// slowly loaded RVE:
//
//   build/continuum_law [n_grains=420] [seed=1]
//
// The packing is that of the Sec. 7 examples (Table 3's contacts, compacted and equilibrated to
// the isotropic 100 kPa as a scene does). For each history (xx, yy, xy strains) the RVE is
// loaded in 1500 increments of one DEM step (as an MPM run of 2e-4 s loads a point over 0.3 s),
// then relaxed 100 steps; the continuum law's stress change is C e (C: the tangent measured with
// 1e-6 over 100 DEM steps, relaxed 100), and with the shear softening C e - 2 G_0 x / (1 + x) e_dev
// (x = gamma / gamma_r, gamma_r from the secant at a shear strain of 1e-3). Then the first
// history is driven as a promotion drives it (increments of at most 1e-5, 3e-6 and 1e-6, one DEM
// step each, then 100 relaxation steps). Prints figures; asserts nothing.
#include <frost/dem/packing.h>
#include <frost/dem/rve.h>
#include <frost/dem/shear_stiffness.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>

using namespace frost::dem;

namespace
{
  std::array<double, 3>
  components(const Mat2 &s, const Mat2 &s0)
  {
    return {{s.xx - s0.xx, s.yy - s0.yy, 0.5 * (s.xy + s.yx - s0.xy - s0.yx)}};
  }

  /// The Frobenius norm of a symmetric 2D tensor given as (xx, yy, xy).
  double
  norm(const std::array<double, 3> &a)
  {
    return std::sqrt(a[0] * a[0] + a[1] * a[1] + 2 * a[2] * a[2]);
  }

  /// The RVE's stress change along the history @p e in @p n increments of one DEM step each,
  /// then relaxed 100 steps, minus the drift of an idle copy over as many steps.
  std::array<double, 3>
  loaded(const RveState &packing, const std::array<double, 3> &e, const unsigned int n)
  {
    Rve        rve(packing), idle(packing);
    const Mat2 d{e[0] / n, e[2] / n, e[2] / n, e[1] / n};
    for (unsigned int i = 0; i < n; ++i)
      rve.apply(d, 0.0, {1, 0});
    const Mat2 s = rve.apply(Mat2{}, 0.0, {100, 0}).stress;
    const Mat2 i = idle.apply(Mat2{}, 0.0, {n + 100, 0}).stress;
    return components(s, i);
  }
} // namespace


int
main(int argc, char **argv)
{
  PackingParameters pk;
  pk.n_grains = argc > 1 ? std::atoi(argv[1]) : 420;
  pk.seed     = argc > 2 ? std::atoi(argv[2]) : 1;
  ContactParameters cp;
  cp.thickness         = 0.1;
  cp.bond_law.dE_c_max = 3e9;
  cp.bond_law.C_n0     = 2e5;
  cp.bond_law.C_t0     = 2e5;
  cp.bond_law.dC_n_max = 5e7;
  cp.bond_law.dC_t_max = 5e7;
  cp.ice_volume_factor = 0.083;
  RveState packing     = generate_random_packing(pk, cp);
  compact_isotropically(packing, pk, nullptr);
  equilibrate_isotropically(packing, 1e5, 1e-4, 2.353e7);

  const auto   C       = secant_stiffness(packing, 0.0, 1e-6, {100, 100});
  const double two_G0  = tangent_shear_stiffness(C);
  const double two_Gs  = shear_secant(packing, 0.0, 1e-3, {1000, 100});
  const double f       = two_Gs / two_G0;
  const double gamma_r = hyperbolic_reference_strain(1e-3, f);
  std::printf("%u grains, seed %u: tangent C_11 %.4e C_22 %.4e C_12 %.4e C_33 %.4e Pa; 2G_0 "
              "%.4e Pa, secant at 1e-3 %.4e Pa, gamma_r %.4e\n",
              pk.n_grains,
              static_cast<unsigned int>(pk.seed),
              C[0][0],
              C[1][1],
              0.5 * (C[0][1] + C[1][0]),
              C[2][2],
              two_G0,
              two_Gs,
              gamma_r);

  const std::array<double, 3> histories[] = {{-8.7e-4, 7e-4, 0},
                                             {-4.35e-4, 3.5e-4, 0},
                                             {-1.7e-3, 1.4e-3, 0},
                                             {-2e-4, 1.5e-4, 0},
                                             {0, 0, 5e-4},
                                             {-5e-4, -5e-4, 0},
                                             {5e-4, 5e-4, 0},
                                             {-3e-4, -3e-4, 3e-4}};
  std::printf("history (xx, yy, xy) | RVE stress change (Pa) | error of the linear law | of the "
              "softened law\n");
  for (const auto &e : histories)
  {
    const auto            r = loaded(packing, e, 1500);
    std::array<double, 3> lin{}, soft{};
    for (unsigned int a = 0; a < 3; ++a)
      lin[a] = C[a][0] * e[0] + C[a][1] * e[1] + C[a][2] * e[2];
    const double m      = 0.5 * (e[0] + e[1]);
    const double dev[3] = {e[0] - m, e[1] - m, e[2]};
    const double gamma  = std::sqrt(0.5 * (dev[0] * dev[0] + dev[1] * dev[1]) + dev[2] * dev[2]);
    const double x      = gamma / gamma_r;
    for (unsigned int a = 0; a < 3; ++a)
      soft[a] = lin[a] - two_G0 * x / (1 + x) * dev[a];
    const std::array<double, 3> dl{{lin[0] - r[0], lin[1] - r[1], lin[2] - r[2]}};
    const std::array<double, 3> ds{{soft[0] - r[0], soft[1] - r[1], soft[2] - r[2]}};
    std::printf("%+.2e %+.2e %+.2e | %8.0f %8.0f %8.0f | %5.0f Pa (%4.1f%%) | %5.0f Pa (%4.1f%%)\n",
                e[0],
                e[1],
                e[2],
                r[0],
                r[1],
                r[2],
                norm(dl),
                100 * norm(dl) / norm(r),
                norm(ds),
                100 * norm(ds) / norm(r));
  }

  // The promotion's drive of the first history, against the slow loading.
  const auto &e    = histories[0];
  const auto  slow = loaded(packing, e, 1500);
  for (const double step : {1e-5, 3e-6, 1e-6})
  {
    const double largest = std::max({std::abs(e[0]), std::abs(e[1]), std::abs(e[2])});
    const auto   m       = static_cast<unsigned int>(std::ceil(largest / step));
    Rve          rve(packing), idle(packing);
    const Mat2   d{e[0] / m, e[2] / m, e[2] / m, e[1] / m};
    for (unsigned int i = 0; i < m; ++i)
      rve.apply(d, 0.0, {1, 0});
    const auto                  s = components(rve.apply(Mat2{}, 0.0, {100, 0}).stress,
                              idle.apply(Mat2{}, 0.0, {m + 100, 0}).stress);
    const std::array<double, 3> diff{{s[0] - slow[0], s[1] - slow[1], s[2] - slow[2]}};
    std::printf("drive in %u increments of at most %.0e, relaxed 100 steps: %.0f Pa from the slow "
                "loading (%.1f%%)\n",
                m,
                step,
                norm(diff),
                100 * norm(diff) / norm(slow));
  }
  return 0;
}
