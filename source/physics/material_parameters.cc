#include <frost/base/input_error.h>
#include <frost/physics/material_parameters.h>
#include <frost/physics/stress_model_registry.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <cmath>

namespace frost
{
  namespace physics
  {
    void
    MaterialParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using dealii::Patterns::Bool;
      using dealii::Patterns::Double;
      prm.enter_subsection("Material");
      prm.declare_entry("Porosity", "0.1647", Double(0, 1), "Initial porosity phi.");
      prm.declare_entry("Phase change",
                        "true",
                        Bool(),
                        "Whether pore water freezes and ice melts by the SFCC (Eq. 3); if false, "
                        "S_l = 1 at every temperature.");
      prm.declare_entry("Grain density", "2650", Double(0), "rho_s (kg/m^3).");
      prm.declare_entry("Water density", "1000", Double(0), "rho_l (kg/m^3).");
      prm.declare_entry("Ice density", "917", Double(0), "rho_c (kg/m^3).");
      prm.declare_entry("Grain specific heat",
                        "4200",
                        Double(0),
                        "c_s (J/kg/C); Table 2 as printed (doc/paper_notes.md).");
      prm.declare_entry("Water specific heat",
                        "800",
                        Double(0),
                        "c_l (J/kg/C); Table 2 as printed.");
      prm.declare_entry("Ice specific heat", "2060", Double(0), "c_c (J/kg/C).");
      prm.declare_entry("Grain conductivity", "2.4", Double(0), "kappa_s (W/m/C).");
      prm.declare_entry("Water conductivity", "0.6", Double(0), "kappa_l (W/m/C).");
      prm.declare_entry("Ice conductivity", "2.2", Double(0), "kappa_c (W/m/C).");
      prm.declare_entry("Grain expansivity", "1.5e-5", Double(0), "beta_s (1/C).");
      prm.declare_entry("Water expansivity", "2.1e-4", Double(0), "beta_l (1/C).");
      prm.declare_entry("Ice expansivity", "1.53e-4", Double(0), "beta_c (1/C).");
      prm.declare_entry("Water bulk modulus", "2.2e9", Double(0), "K_l (Pa).");
      prm.declare_entry("Expansivity factor",
                        "1",
                        Double(0),
                        "Factor on beta_m in the mass balance: 1 as printed (Eq. 2), 3 as in the "
                        "authors' public code (doc/paper_notes.md).");
      prm.declare_entry("Ice term of the mass balance",
                        "H2O conserving",
                        dealii::Patterns::Selection("H2O conserving|as printed"),
                        "Factor on div v_s in the mass balance (Eq. 2): 'H2O conserving' 1 - "
                        "zeta S_c, exact for incompressible grains with the ice moving with "
                        "them; 'as printed' 1 - zeta n_c, which loses H2O mass where frozen soil "
                        "deforms (doc/design_decisions.md).");
      prm.declare_entry("Hydraulic conductivity",
                        "1e-3",
                        Double(0),
                        "k_a (m/s) of the unfrozen soil; the relative conductivity k_r(S_l) of "
                        "Eq. 6 scales it in partly frozen soil.");
      prm.declare_entry(
          "Conductivity gravity",
          "9.81",
          Double(0),
          "g (m/s^2) in the drag coefficient rho_l g / (k_a k_r) (Eq. 5), which turns "
          "the hydraulic conductivity into a permeability. It is a constant of the "
          "conductivity and independent of the body force (Mechanics/Gravity).");
      prm.declare_entry(
          "Effective stress model",
          "linear thermo-elastic",
          dealii::Patterns::List(dealii::Patterns::Selection(StressModelRegistry::names()), 1),
          "Model that returns the effective stress of the points, one per "
          "material separated by commas: material k (the points' 'Material "
          "points/Material id') uses the k-th; materials share the other entries of "
          "this subsection. The models: " +
              StressModelRegistry::descriptions());
      prm.declare_entry("RVE p-wave modulus",
                        "23.53e6",
                        Double(0),
                        "Constrained modulus (Pa) of the stiffest state the RVEs reach, for the "
                        "p-wave time-step limit of DEM RVE materials. The calibrated unfrozen RVE "
                        "has 23.5 MPa (doc/dem.md); frozen RVEs are stiffer.");
      prm.declare_entry("Lame lambda",
                        "4.41e6",
                        Double(),
                        "Lame constant lambda (Pa) of the linear thermo-elastic model (Sec. 6.1: "
                        "4.41 MPa).");
      prm.declare_entry("Shear modulus",
                        "9.56e6",
                        Double(0),
                        "Shear modulus G (Pa) of the linear thermo-elastic model (Sec. 6.1: "
                        "lambda + 2 G = 23.53 MPa).");
      prm.declare_entry("SFCC P0", "1e5", Double(0), "P_0 of the SFCC (Pa), Eq. 3.");
      prm.declare_entry("SFCC lambda",
                        "0.4",
                        Double(0, 1),
                        "lambda of the SFCC and of k_r (Eqs. 3, 6).");
      prm.declare_entry("Latent heat", "334e3", Double(0), "L_f (J/kg).");
      prm.leave_subsection();
    }


    void
    MaterialParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Material");
      porosity                  = prm.get_double("Porosity");
      phase_change              = prm.get_bool("Phase change");
      phases.rho_s              = prm.get_double("Grain density");
      phases.rho_l              = prm.get_double("Water density");
      phases.rho_c              = prm.get_double("Ice density");
      phases.c_s                = prm.get_double("Grain specific heat");
      phases.c_l                = prm.get_double("Water specific heat");
      phases.c_c                = prm.get_double("Ice specific heat");
      phases.kappa_s            = prm.get_double("Grain conductivity");
      phases.kappa_l            = prm.get_double("Water conductivity");
      phases.kappa_c            = prm.get_double("Ice conductivity");
      phases.beta_s             = prm.get_double("Grain expansivity");
      phases.beta_l             = prm.get_double("Water expansivity");
      phases.beta_c             = prm.get_double("Ice expansivity");
      phases.K_l                = prm.get_double("Water bulk modulus");
      phases.expansivity_factor = prm.get_double("Expansivity factor");
      ice_volume_term           = prm.get("Ice term of the mass balance") == "as printed"
                                      ? IceVolumeTerm::as_printed
                                      : IceVolumeTerm::h2o_conserving;
      hydraulic_conductivity    = prm.get_double("Hydraulic conductivity");
      conductivity_gravity      = prm.get_double("Conductivity gravity");
      lame_lambda               = prm.get_double("Lame lambda");
      shear_modulus             = prm.get_double("Shear modulus");
      stress_models = dealii::Utilities::split_string_list(prm.get("Effective stress model"), ',');
      rve_p_wave_modulus         = prm.get_double("RVE p-wave modulus");
      freezing_curve.P0          = prm.get_double("SFCC P0");
      freezing_curve.lambda      = prm.get_double("SFCC lambda");
      freezing_curve.latent_heat = prm.get_double("Latent heat");
      freezing_curve.ice_density = phases.rho_c;
      prm.leave_subsection();
      if (!(phases.rho_s > 0 && phases.rho_l > 0 && phases.rho_c > 0))
        throw InputError("Subsection 'Material': the densities must be positive.");
      if (!(freezing_curve.lambda > 0 && freezing_curve.lambda < 1) || !(freezing_curve.P0 > 0))
        throw InputError("Subsection 'Material': need 0 < 'SFCC lambda' < 1 and 'SFCC P0' > 0.");
      // The mass balance and the drag divide by these; the pattern Double(0) admits 0.
      if (!(porosity < 1))
        throw InputError("Subsection 'Material': 'Porosity' must be below 1 (a soil has grains).");
      if (!(hydraulic_conductivity > 0) || !(phases.K_l > 0) || !(conductivity_gravity > 0))
        throw InputError("Subsection 'Material': 'Hydraulic conductivity', 'Water bulk modulus' "
                         "and 'Conductivity gravity' must be positive (the drag and the mass "
                         "balance divide by them; for a soil without water flow keep them and set "
                         "'Hydraulics/Enabled = false').");
      if (!(rve_p_wave_modulus > 0))
        throw InputError("Subsection 'Material': 'RVE p-wave modulus' must be positive (it sets "
                         "the time-step limit of DEM RVE materials).");
      if (!(lame_lambda + 2 * shear_modulus > 0) || !(shear_modulus > 0))
        throw InputError("Subsection 'Material': the linear thermo-elastic model needs "
                         "'Shear modulus' > 0 and 'Lame lambda' + 2 'Shear modulus' > 0.");
    }
    double
    MaterialParameters::energy_density(const double T) const
    {
      auto C = [&](const double tau)
      { return heat_capacity(phases, VolumeFractions::of(porosity, liquid_saturation(tau))); };
      // The SFCC is steep just below 0 C: the panels are graded towards 0.
      const unsigned int n        = 400;
      double             integral = 0;
      for (unsigned int k = 0; k < n; ++k)
      {
        const double a = T * std::pow(double(k) / n, 2), b = T * std::pow(double(k + 1) / n, 2);
        integral += (b - a) / 6 * (C(a) + 4 * C(0.5 * (a + b)) + C(b));
      }
      const double latent = phase_change ? phases.rho_c * freezing_curve.latent_heat * porosity *
                                               (1 - liquid_saturation(T))
                                         : 0.0;
      return integral - latent;
    }
  } // namespace physics
} // namespace frost
