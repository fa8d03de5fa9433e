#pragma once

#include <frost/physics/freezing_curve.h>
#include <frost/physics/mixture.h>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  namespace physics
  {
    /**
     * Subsection "Material": the mixture of grains, pore water and ice (paper Sec. 2, Table 2) and
     * its freezing curve. Defaults are Table 2 as printed (doc/paper_notes.md).
     */
    struct MaterialParameters
    {
      PhaseProperties phases;
      FreezingCurve   freezing_curve;
      double          porosity               = 0.1647;
      bool            phase_change           = true;
      double          hydraulic_conductivity = 1e-3; ///< k_a (m/s)
      double          conductivity_gravity   = 9.81; ///< g in rho_l g / (k_a k_r)
      double          lame_lambda            = 4.41e6;
      double          shear_modulus          = 9.56e6;
      /// The effective-stress model of each material, by its registered name
      /// (StressModelRegistry): material k, the points' 'Material points/Material id', uses
      /// entry k.
      std::vector<std::string> stress_models      = {"linear thermo-elastic"};
      double                   rve_p_wave_modulus = 23.53e6;
      /// The factor on div v_s in the mass balance (Eq. 2). Exact for incompressible grains and
      /// ice that moves with them is 1 - zeta S_c; Eq. 2 prints 1 - zeta n_c, which drops the
      /// term zeta S_c n_s div v_s and so loses H2O mass where frozen soil deforms
      /// (doc/design_decisions.md, tests/mpm/freeze_thaw_mass).
      enum class IceVolumeTerm
      {
        h2o_conserving,
        as_printed
      };
      IceVolumeTerm ice_volume_term = IceVolumeTerm::h2o_conserving;

      /// 1 - zeta S_c or 1 - zeta n_c (Eq. 2) at porosity phi and liquid saturation S_l.
      double
      solid_divergence_factor(const double phi, const double S_l) const
      {
        const double S_c = 1 - S_l;
        return 1 - phases.zeta() * (ice_volume_term == IceVolumeTerm::as_printed ? phi * S_c : S_c);
      }

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);

      /// Liquid saturation at T (1 without phase change).
      double
      liquid_saturation(const double T) const
      {
        return phase_change ? freezing_curve.liquid_saturation(T) : 1.0;
      }

      /// Heat capacity per volume including the latent heat of the ice that melts or forms with T:
      /// C_m + rho_c L_f phi dS_l/dT (Eq. 7 with D S_l / Dt = S_l'(T) D T / Dt), at porosity phi.
      double
      apparent_heat_capacity(const double T, const double phi) const
      {
        const double S_l = liquid_saturation(T);
        double       C   = heat_capacity(phases, VolumeFractions::of(phi, S_l));
        if (phase_change)
          C += phases.rho_c * freezing_curve.latent_heat * phi *
               freezing_curve.liquid_saturation_derivative(T);
        return C;
      }

      /// The same at the initial porosity.
      double
      apparent_heat_capacity(const double T) const
      {
        return apparent_heat_capacity(T, porosity);
      }

      /// Energy per volume relative to unfrozen soil at 0 C, latent heat included:
      /// e(T) = int_0^T C_m(S_l(tau)) dtau - rho_c L_f phi (1 - S_l(T)), so that de = C_m dT +
      /// rho_c L_f phi dS_l (Eq. 7). The integral is evaluated by composite Simpson's rule.
      double
      energy_density(double T) const;

      /// kappa_m at T and porosity phi.
      double
      conductivity(const double T, const double phi) const
      {
        return thermal_conductivity(phases, VolumeFractions::of(phi, liquid_saturation(T)));
      }

      double
      conductivity(const double T) const
      {
        return conductivity(T, porosity);
      }
    };
  } // namespace physics
} // namespace frost
