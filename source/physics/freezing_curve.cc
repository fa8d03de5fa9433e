#include <frost/physics/freezing_curve.h>

#include <algorithm>
#include <cmath>

namespace frost
{
  namespace physics
  {
    namespace
    {
      constexpr double kelvin = 273.15;
    }

    double
    FreezingCurve::liquid_saturation(const double T) const
    {
      if (T >= 0)
        return 1.0;
      // x = -(rho_c L_f / P_0) ln((T + 273.15) / 273.15) >= 0 below freezing.
      const double x = -ice_density * latent_heat / P0 * std::log((T + kelvin) / kelvin);
      return std::pow(1.0 + std::pow(x, 1.0 / (1.0 - lambda)), -lambda);
    }


    double
    FreezingCurve::liquid_saturation_derivative(const double T) const
    {
      if (T >= 0)
        return 0.0;
      const double a  = ice_density * latent_heat / P0;
      const double x  = -a * std::log((T + kelvin) / kelvin);
      const double n  = 1.0 / (1.0 - lambda);
      const double xn = std::pow(x, n);
      // dS/dx = -lambda (1 + x^n)^(-lambda - 1) n x^(n - 1); dx/dT = -a / (T + 273.15).
      const double dS_dx = -lambda * std::pow(1.0 + xn, -lambda - 1.0) * n * xn / x;
      return dS_dx * (-a / (T + kelvin));
    }


    double
    FreezingCurve::relative_permeability(const double S_l) const
    {
      const double s = std::clamp(S_l, 0.0, 1.0);
      const double b = 1.0 - std::pow(1.0 - std::pow(s, 1.0 / lambda), lambda);
      return std::sqrt(s) * b * b;
    }
  } // namespace physics
} // namespace frost
