#pragma once

namespace frost
{
  namespace dem
  {
    /**
     * The dependence of bond strength and contact stiffness on ice saturation S_c
     * (paper Eqs. 45, 48-50).
     */
    struct IceBondLaw
    {
      double m        = 2.0; ///< shape parameter of Phi (Eq. 50)
      double E_c0     = 6e8; ///< Young's modulus of unfrozen grains (Pa)
      double dE_c_max = 0.0; ///< maximum additional modulus when frozen (Pa)
      double C_n0     = 0.0; ///< normal bond strength without ice (Pa)
      double dC_n_max = 0.0; ///< maximum additional normal strength (Pa)
      double C_t0     = 0.0; ///< tangential bond strength without ice (Pa)
      double dC_t_max = 0.0; ///< maximum additional tangential strength (Pa)

      /// Phi(S_c) = 1 - (1 - S_c^m)^m, S_c clamped to [0, 1] (Eq. 50).
      double
      phi(double S_c) const;

      /// E_c = E_c0 + dE_c_max Phi(S_c) (Eq. 49 in terms of Young's modulus).
      double
      youngs_modulus(double S_c) const
      {
        return youngs_modulus_at_phi(phi(S_c));
      }

      /// C_n = C_n0 + dC_n_max Phi(S_c) (Eq. 48).
      double
      normal_strength(double S_c) const
      {
        return normal_strength_at_phi(phi(S_c));
      }

      /// C_t = C_t0 + dC_t_max Phi(S_c) (Eq. 48).
      double
      tangential_strength(double S_c) const
      {
        return tangential_strength_at_phi(phi(S_c));
      }

      /// @{
      /// The same at a given Phi, for a caller that needs all three at one S_c (one Phi, whose
      /// two powers an RVE with ice pays at every DEM step).
      double
      youngs_modulus_at_phi(double Phi) const
      {
        return E_c0 + dE_c_max * Phi;
      }

      double
      normal_strength_at_phi(double Phi) const
      {
        return C_n0 + dC_n_max * Phi;
      }

      double
      tangential_strength_at_phi(double Phi) const
      {
        return C_t0 + dC_t_max * Phi;
      }
      /// @}
    };

    /**
     * Equivalent radius of a soil-ice grain (Eq. 45): r_eq = r_0 sqrt((1 - phi_0 + f (phi_0 +
     * eps_v) S_c) / (1 - phi_0)), with phi_0 the initial porosity and eps_v = V / V_0 - 1 the
     * volumetric strain of the RVE (expansion positive). f = 1 is Eq. 45 as printed: the grains
     * take the whole ice volume. f = 1 - rho_c / rho_l lets them take only the expansion of the
     * water that froze (doc/design_decisions.md, "Ice in the grains").
     */
    double
    equivalent_radius(double r_0, double porosity_0, double eps_v, double S_c, double f = 1.0);

    /**
     * The factor r_eq / r_0 of Eq. 45, the same for every grain of an RVE: equivalent_radius() is
     * r_0 times it, bitwise, so an RVE computes it once per update of its radii.
     */
    double
    equivalent_radius_factor(double porosity_0, double eps_v, double S_c, double f = 1.0);
  } // namespace dem
} // namespace frost
