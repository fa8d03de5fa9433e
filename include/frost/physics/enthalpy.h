#pragma once

#include <frost/physics/material_parameters.h>

#include <vector>

namespace frost
{
  namespace physics
  {
    /**
     * The volumetric energy of a material, latent heat included, as a state function of the
     * temperature, and its inverse: the enthalpy form of Eq. 7 that the heat step uses to keep
     * the latent heat exact over a step (doc/design_decisions.md, "The heat step in enthalpy
     * form").
     *
     * e(T; phi) = int_0^T C_m dtau - rho_c L_f phi (1 - S_l(T)), 0 for unfrozen soil at 0 C, so
     * that de = C_m dT + rho_c L_f phi dS_l. It is affine in the porosity:
     * e = (1 - phi) rho_s c_s T + phi g(T) with
     * g(T) = rho_c c_c T + (rho_l c_l - rho_c c_c) G(T) - rho_c L_f (1 - S_l(T)),
     * G(T) = int_0^T S_l dtau, so one table of G serves every point whatever its porosity. G is
     * tabulated on nodes graded towards 0 C, where S_l is steep, and interpolated by cubic Hermite
     * polynomials with its exact derivative S_l (about 1e-12 of rho_c L_f phi). Above 0 C, and
     * without phase change, e is linear and its inverse exact.
     */
    class Enthalpy
    {
    public:
      explicit Enthalpy(const MaterialParameters &material);

      /// e(T; phi), J/m^3.
      double
      energy(double T, double phi) const;

      /**
       * T with e(T; phi) = @p e: a Newton iteration on the strictly increasing e, kept inside a
       * bracket that is halved when a step leaves it, started from @p guess. Converges to a
       * relative 1e-13 of the temperature.
       */
      double
      temperature(double e, double phi, double guess) const;

      /// de/dT = C_m + rho_c L_f phi dS_l/dT (the apparent heat capacity).
      double
      apparent_capacity(double T, double phi) const;

      /// Below this temperature (C) G is continued with the slope of the table's last node.
      static constexpr double coldest_tabulated = -200.0;

    private:
      /// G(T) = int_0^T S_l for T < 0.
      double
      saturation_integral(double T) const;

      MaterialParameters  material;
      double              grains;     ///< rho_s c_s (the factor of 1 - phi)
      double              ice_heat;   ///< rho_c c_c
      double              water_heat; ///< rho_l c_l
      double              latent;     ///< rho_c L_f
      std::vector<double> nodes, integral, saturation;
    };
  } // namespace physics
} // namespace frost
