// Small hand-built RVE states for the frost-dem tests.
#pragma once

#include <frost/dem/packing.h>
#include <frost/dem/rve_state.h>

#include <cmath>
#include <vector>

namespace dem_test
{
  using namespace frost::dem;

  /// A state with grains at Cartesian positions @p x and radii @p r in the cell @p cell.
  inline RveState
  make_state(const Mat2                &cell,
             const std::vector<Vec2>   &x,
             const std::vector<double> &r,
             const ContactParameters   &parameters)
  {
    RveState s;
    s.parameters = parameters;
    s.cell       = cell;
    s.grains.resize(x.size());
    const Mat2 inv  = cell.inverse();
    double     area = 0;
    for (std::size_t k = 0; k < x.size(); ++k)
    {
      const Vec2 f         = inv * x[k];
      s.grains.sx[k]       = f.x;
      s.grains.sy[k]       = f.y;
      s.grains.r0[k]       = r[k];
      s.grains.r[k]        = r[k];
      const double m       = parameters.grain_density * M_PI * r[k] * r[k] * parameters.thickness;
      s.grains.inv_mass[k] = 1 / m;
      s.grains.inv_inertia[k] = 1 / (0.5 * m * r[k] * r[k]);
      area += M_PI * r[k] * r[k];
    }
    s.reference_cell   = cell;
    s.initial_porosity = 1 - area / std::abs(cell.determinant());
    return s;
  }

  /// Frictional parameters without damping, unit thickness.
  inline ContactParameters
  plain_parameters()
  {
    ContactParameters p;
    p.bond_law.E_c0   = 6e8;
    p.stiffness_ratio = 0.8;
    p.friction        = 0.5;
    p.local_damping   = 0.0;
    p.thickness       = 1.0;
    return p;
  }
  /// A packing of @p n grains (radii 3-7 mm) compacted to 100 kPa, with the default contact law,
  /// out-of-plane thickness 0.1 m and the changes @p adjust makes to the parameters.
  template <class Adjust>
  RveState
  compacted_packing(const unsigned int n, const std::uint64_t seed, Adjust adjust)
  {
    PackingParameters pk;
    pk.n_grains = n;
    pk.seed     = seed;
    ContactParameters cp;
    cp.thickness = 0.1;
    adjust(cp);
    RveState state = generate_random_packing(pk, cp);
    compact_isotropically(state, pk, nullptr);
    return state;
  }

  inline RveState
  compacted_packing(const unsigned int n, const std::uint64_t seed)
  {
    return compacted_packing(n, seed, [](ContactParameters &) {});
  }

  /// compacted_packing() with ice bonds that break within a test's few calls: bond strengths
  /// that grow by @p dC_max with S_c, and a frozen modulus 1 GPa above the unfrozen one.
  inline RveState
  bonded_packing(const unsigned int n, const std::uint64_t seed, const double dC_max)
  {
    return compacted_packing(n,
                             seed,
                             [dC_max](ContactParameters &cp)
                             {
                               cp.bond_law.dC_n_max = dC_max;
                               cp.bond_law.dC_t_max = dC_max;
                               cp.bond_law.dE_c_max = 1e9;
                             });
  }
} // namespace dem_test
