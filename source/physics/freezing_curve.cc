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
      // x = -(rho_c L_f / P_0) ln((T + 273.15) / 273.15) >= 0 below freezing; log1p keeps x
      // accurate (and non-zero) for the tiny |T| that interpolation produces near 0 C.
      const double x = -ice_density * latent_heat / P0 * std::log1p(T / kelvin);
      return std::pow(1.0 + std::pow(x, 1.0 / (1.0 - lambda)), -lambda);
    }


    double
    FreezingCurve::liquid_saturation_derivative(const double T) const
    {
      if (T >= 0)
        return 0.0;
      const double a = ice_density * latent_heat / P0;
      const double x = -a * std::log1p(T / kelvin);
      const double n = 1.0 / (1.0 - lambda);
      // dS/dx = -lambda n x^(n - 1) (1 + x^n)^(-lambda - 1) = -lambda n S / (x + x^(1 - n));
      // dx/dT = -a / (T + 273.15). The second form is finite for every x >= 0: x^n / x is
      // 0/0 = NaN at x = 0 (tiny negative T, a zero latent heat), and x^(n - 1) overflows to
      // inf times a zero power for lambda close to 1.
      const double S     = std::pow(1.0 + std::pow(x, n), -lambda);
      const double dS_dx = -lambda * n * S / (x + std::pow(x, 1.0 - n));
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
