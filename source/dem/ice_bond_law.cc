#include <frost/dem/ice_bond_law.h>

#include <algorithm>
#include <cmath>

namespace frost
{
  namespace dem
  {
    double
    IceBondLaw::phi(const double S_c) const
    {
      const double s = std::clamp(S_c, 0.0, 1.0);
      return 1.0 - std::pow(1.0 - std::pow(s, m), m);
    }


    double
    equivalent_radius(const double r_0,
                      const double porosity_0,
                      const double eps_v,
                      const double S_c,
                      const double f)
    {
      return r_0 * equivalent_radius_factor(porosity_0, eps_v, S_c, f);
    }


    double
    equivalent_radius_factor(const double porosity_0,
                             const double eps_v,
                             const double S_c,
                             const double f)
    {
      const double s       = std::clamp(S_c, 0.0, 1.0);
      const double pore    = std::max(porosity_0 + eps_v, 0.0);
      const double solid_0 = 1.0 - porosity_0;
      return std::sqrt((solid_0 + f * pore * s) / solid_0);
    }
  } // namespace dem
} // namespace frost
