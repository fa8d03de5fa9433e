#pragma once

namespace frost
{
  namespace physics
  {
    /**
     * Soil freezing characteristic curve (paper Eq. 3, a van Genuchten form) and the relative
     * hydraulic conductivity (Eq. 6). Above 0 C the pores hold no ice: S_l = 1
     * (doc/paper_notes.md).
     */
    struct FreezingCurve
    {
      double P0          = 1e5;   ///< P_0 (Pa)
      double lambda      = 0.4;   ///< shape constant lambda of Eqs. 3 and 6 (not a Lame constant)
      double ice_density = 917.0; ///< rho_c (kg/m^3)
      double latent_heat = 334e3; ///< L_f (J/kg), doc/paper_notes.md

      /// S_l(T) of Eq. 3 (T in C).
      double
      liquid_saturation(double T) const;

      /// dS_l / dT (1/C), analytically; 0 for T >= 0.
      double
      liquid_saturation_derivative(double T) const;

      /// k_r(S_l) = sqrt(S_l) [1 - (1 - S_l^(1/lambda))^lambda]^2 (Eq. 6).
      double
      relative_permeability(double S_l) const;
    };
  } // namespace physics
} // namespace frost
