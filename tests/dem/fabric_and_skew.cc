// Contact fabric and periodic contacts in a skewed cell.
// 1. Contacts with normals at known angles give the fabric tensor <n (x) n> and the Fourier fit
//    a cos 2 theta_a = 2 (F_xx - F_yy), a sin 2 theta_a = 4 F_xy.
// 2. In a sheared (skewed) periodic cell, a pair that touches across the periodic boundary is
//    found and carries the same force as the same pair placed in the cell's interior.
#include <frost/dem/contact_force.h>
#include <frost/dem/fabric.h>
#include <frost/dem/neighbor_search.h>

#include <frost_tests.h>

#include "dem_test_tools.h"

using namespace frost::dem;

namespace
{
  /// Force on grain 1 from a two-grain state after one force evaluation.
  Vec2
  force_on_second(RveState &s)
  {
    NeighborSearch search;
    search.rebuild(s);
    BondCounters ev;
    compute_contact_forces(s, ContactLaw::at_saturation(s.parameters, 0.0), Mat2{}, 1e-7, ev);
    return {s.grains.fx[1], s.grains.fy[1]};
  }
} // namespace

int
main()
{
  const ContactParameters p = dem_test::plain_parameters();
  const double            r = 5e-3, overlap = 1e-5;

  // 1. Four pairs, each overlapping, far apart, with normals at 0, 0, 30 and 90 degrees.
  {
    std::vector<Vec2>   x;
    std::vector<double> radii;
    const double        angles[] = {0.0, 0.0, M_PI / 6, M_PI / 2};
    for (int k = 0; k < 4; ++k)
    {
      const Vec2 c{0.05 + 0.1 * k, 0.2};
      x.push_back(c);
      x.push_back(c + (2 * r - overlap) * Vec2{std::cos(angles[k]), std::sin(angles[k])});
      radii.push_back(r);
      radii.push_back(r);
    }
    RveState       s = dem_test::make_state(Mat2{0.4, 0, 0, 0.4}, x, radii, p);
    NeighborSearch search;
    search.rebuild(s);
    const Fabric f   = contact_fabric(s, 6);
    double       Fxx = 0, Fxy = 0, Fyy = 0;
    for (const double a : angles)
    {
      Fxx += std::cos(a) * std::cos(a) / 4;
      Fxy += std::cos(a) * std::sin(a) / 4;
      Fyy += std::sin(a) * std::sin(a) / 4;
    }
    frost_tests::check(f.n_contacts == 4, "four contacts in the fabric");
    frost_tests::check_close("F_xx", f.tensor.xx, Fxx, 1e-12);
    frost_tests::check_close("F_xy", f.tensor.xy, Fxy, 1e-12);
    frost_tests::check_close("F_yy", f.tensor.yy, Fyy, 1e-12);
    frost_tests::check_close("anisotropy a",
                             f.anisotropy,
                             std::hypot(2 * (Fxx - Fyy), 4 * Fxy),
                             1e-12);
    frost_tests::check_close("histogram bin [0, 30) deg", f.histogram[0], 0.5, 1e-12);
    frost_tests::check_close("histogram bin [30, 60) deg", f.histogram[1], 0.25, 1e-12);
    frost_tests::check_close("histogram bin [90, 120) deg", f.histogram[3], 0.25, 1e-12);
  }

  // 2. A cell sheared by 0.6 and stretched: H = [[0.12, 0.072], [0, 0.1]].
  {
    const Mat2   H{0.12, 0.072, 0.0, 0.1};
    const double angle = 1.1;
    const Vec2   n{std::cos(angle), std::sin(angle)};
    const Vec2   branch = (2 * r - overlap) * n;
    // Interior: both grains well inside.
    RveState inside = dem_test::make_state(H, {{0.09, 0.05}, Vec2{0.09, 0.05} + branch}, {r, r}, p);
    // Across the boundary: grain 0 near the top face, grain 1 beyond it, wrapped by the lattice
    // vector b = (0.072, 0.1) back into the cell.
    const Vec2 a0{0.07, 0.098};
    const Vec2 b1     = a0 + branch - Vec2{0.072, 0.1};
    RveState   across = dem_test::make_state(H, {a0, b1}, {r, r}, p);
    const Vec2 f_in = force_on_second(inside), f_across = force_on_second(across);
    frost_tests::check(across.pairs.size() == 1 && across.pairs[0].image_y == 1,
                       "skewed cell: the pair is found through the periodic image");
    frost_tests::check_close("force across the boundary, x", f_across.x, f_in.x, 1e-9);
    frost_tests::check_close("force across the boundary, y", f_across.y, f_in.y, 1e-9);
    frost_tests::check_close("force magnitude k_n overlap",
                             norm(f_in),
                             p.bond_law.E_c0 * r * overlap,
                             1e-9);
  }
  return frost_tests::finish();
}
