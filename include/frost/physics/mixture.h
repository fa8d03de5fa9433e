#pragma once

namespace frost
{
  namespace physics
  {
    /// Intrinsic properties of the three phases: grains (s), liquid water (l), ice (c).
    struct PhaseProperties
    {
      double rho_s = 2650, rho_l = 1000, rho_c = 917;     ///< densities (kg/m^3)
      double c_s = 4200, c_l = 800, c_c = 2060;           ///< specific heats (J/kg/C), Table 2
      double kappa_s = 2.4, kappa_l = 0.6, kappa_c = 2.2; ///< conductivities (W/m/C)
      double beta_s = 1.5e-5, beta_l = 2.1e-4, beta_c = 1.53e-4; ///< expansivities (1/C)
      double K_l = 2.2e9;                                        ///< liquid bulk modulus (Pa)
      /// Factor on beta_m in the mass balance (doc/paper_notes.md): 1 follows the printed Eq. 2 and
      /// the analytical solution; 3 is the authors' public code.
      double expansivity_factor = 1.0;

      /// zeta = 1 - rho_c / rho_l, the volume expansion of water on freezing (Eq. 2).
      double
      zeta() const
      {
        return 1.0 - rho_c / rho_l;
      }
    };

    /// Volume fractions n_s, n_l, n_c of a mixture (Eq. 1): n_l = phi S_l, n_c = phi (1 - S_l).
    struct VolumeFractions
    {
      double n_s = 0, n_l = 0, n_c = 0;

      static VolumeFractions
      of(const double porosity, const double S_l)
      {
        return {1.0 - porosity, porosity * S_l, porosity * (1.0 - S_l)};
      }
    };

    /// rho_m = n_s rho_s + n_c rho_c + n_l rho_l (Eq. 4).
    inline double
    mixture_density(const PhaseProperties &p, const VolumeFractions &n)
    {
      return n.n_s * p.rho_s + n.n_l * p.rho_l + n.n_c * p.rho_c;
    }

    /// C_m = n_s rho_s c_s + n_l rho_l c_l + n_c rho_c c_c (Eq. 7), J/m^3/C.
    inline double
    heat_capacity(const PhaseProperties &p, const VolumeFractions &n)
    {
      return n.n_s * p.rho_s * p.c_s + n.n_l * p.rho_l * p.c_l + n.n_c * p.rho_c * p.c_c;
    }

    /// kappa_m = n_s kappa_s + n_l kappa_l + n_c kappa_c (Eq. 7), W/m/C.
    inline double
    thermal_conductivity(const PhaseProperties &p, const VolumeFractions &n)
    {
      return n.n_s * p.kappa_s + n.n_l * p.kappa_l + n.n_c * p.kappa_c;
    }

    /// beta_m = n_s beta_s + n_l beta_l + (1 - zeta) n_c beta_c (Eq. 2), times the convention
    /// factor of PhaseProperties.
    inline double
    mixture_expansivity(const PhaseProperties &p, const VolumeFractions &n)
    {
      return p.expansivity_factor *
             (n.n_s * p.beta_s + n.n_l * p.beta_l + (1.0 - p.zeta()) * n.n_c * p.beta_c);
    }
  } // namespace physics
} // namespace frost
