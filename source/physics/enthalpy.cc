#include <frost/physics/enthalpy.h>

#include <algorithm>
#include <cmath>

namespace frost
{
  namespace physics
  {
    namespace
    {
      /// Table nodes T_k = coldest (k / K)^2: 1.2e-5 C apart at 0 C, 0.1 C at -200 C.
      constexpr unsigned int n_panels = 4096;
    } // namespace


    Enthalpy::Enthalpy(const MaterialParameters &material)
        : material(material)
        , grains(material.phases.rho_s * material.phases.c_s)
        , ice_heat(material.phases.rho_c * material.phases.c_c)
        , water_heat(material.phases.rho_l * material.phases.c_l)
        , latent(material.phases.rho_c * material.freezing_curve.latent_heat)
    {
      if (!material.phase_change)
        return;
      nodes.resize(n_panels + 1);
      integral.resize(n_panels + 1);
      saturation.resize(n_panels + 1);
      for (unsigned int k = 0; k <= n_panels; ++k)
      {
        const double s = double(k) / n_panels;
        nodes[k]       = coldest_tabulated * s * s;
        saturation[k]  = material.freezing_curve.liquid_saturation(nodes[k]);
      }
      // Three-point Gauss-Legendre on each panel [nodes[k + 1], nodes[k]].
      const double r = std::sqrt(0.6);
      integral[0]    = 0;
      for (unsigned int k = 0; k < n_panels; ++k)
      {
        const double mid = 0.5 * (nodes[k] + nodes[k + 1]), half = 0.5 * (nodes[k] - nodes[k + 1]);
        const auto  &c   = material.freezing_curve;
        const double sum = 5 * c.liquid_saturation(mid - r * half) + 8 * c.liquid_saturation(mid) +
                           5 * c.liquid_saturation(mid + r * half);
        integral[k + 1] = integral[k] - half * sum / 9;
      }
    }


    double
    Enthalpy::saturation_integral(const double T) const
    {
      if (!(T > coldest_tabulated)) // NaN as well: it stays NaN
        return integral.back() + saturation.back() * (T - coldest_tabulated);
      // nodes decrease with k: find k with nodes[k + 1] <= T <= nodes[k].
      unsigned int k = std::min<unsigned int>(
          n_panels - 1,
          static_cast<unsigned int>(std::sqrt(T / coldest_tabulated) * n_panels));
      while (k > 0 && nodes[k] < T)
        --k;
      while (k + 1 < n_panels && nodes[k + 1] > T)
        ++k;
      const double h = nodes[k + 1] - nodes[k], s = (T - nodes[k]) / h, s2 = s * s, s3 = s2 * s;
      return (2 * s3 - 3 * s2 + 1) * integral[k] + (s3 - 2 * s2 + s) * h * saturation[k] +
             (3 * s2 - 2 * s3) * integral[k + 1] + (s3 - s2) * h * saturation[k + 1];
    }


    double
    Enthalpy::energy(const double T, const double phi) const
    {
      if (!material.phase_change || T >= 0)
        return ((1 - phi) * grains + phi * water_heat) * T;
      const double S_l = material.freezing_curve.liquid_saturation(T);
      return (1 - phi) * grains * T +
             phi * (ice_heat * T + (water_heat - ice_heat) * saturation_integral(T) -
                    latent * (1 - S_l));
    }


    double
    Enthalpy::apparent_capacity(const double T, const double phi) const
    {
      return material.apparent_heat_capacity(T, phi);
    }


    double
    Enthalpy::temperature(const double e, const double phi, const double guess) const
    {
      // Unfrozen (e >= e(0) = 0) or no phase change: e is linear in T. NaN stays NaN, for the
      // checks of the state to find.
      if (!material.phase_change || !(e < 0))
        return e / ((1 - phi) * grains + phi * water_heat);
      // e(T) <= C_min T for T < 0 (the latent term only lowers it), so T = e / C_min lies at or
      // below the solution, and e(0) = 0 > e above it. The SFCC ends at absolute zero: an energy
      // below e there has no temperature, and NaN says so to the state check (an iteration that ran
      // into the NaN of log1p would have settled on -273.15 C).
      const double C_min = (1 - phi) * grains + phi * std::min(ice_heat, water_heat);
      const double T_abs = -273.15 * (1 - 1e-12);
      double       lo = std::max(e / C_min, T_abs), hi = 0;
      if (lo == T_abs && !(energy(T_abs, phi) <= e))
        return std::nan("");
      double T = std::clamp(guess, lo, hi);
      for (unsigned int it = 0; it < 200; ++it)
      {
        const double f = energy(T, phi) - e;
        if (f == 0)
          return T;
        (f > 0 ? hi : lo) = T;
        double next       = T - f / apparent_capacity(T, phi);
        if (!(next > lo && next < hi))
          next = 0.5 * (lo + hi);
        if (std::abs(next - T) <= 1e-13 * std::max(1.0, std::abs(T)))
          return next;
        T = next;
      }
      return T;
    }
  } // namespace physics
} // namespace frost
