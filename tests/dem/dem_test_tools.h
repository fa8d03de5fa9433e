// Small hand-built RVE states for the frost-dem tests.
#pragma once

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
} // namespace dem_test
