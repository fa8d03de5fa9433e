#include <frost/base/expression.h>
#include <frost/base/input_error.h>
#include <frost/dem/neighbor_search.h>
#include <frost/dem/state_file.h>
#include <frost/physics/dem_rve_parameters.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace frost
{
  namespace physics
  {
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::FileName;
    using dealii::Patterns::Integer;
    using dealii::Patterns::Selection;

    namespace
    {
      const char *const criterion_names = "temperature|ice saturation|strain|stress ratio|region";
    }


    void
    PromotionParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Where needed");
      prm.declare_entry(
          "Criteria",
          "ice saturation",
          dealii::Patterns::MultipleSelection(criterion_names),
          "For 'Material/Effective stress model = DEM RVE where needed': what gives a point its "
          "own DEM RVE (any of them; the point keeps it from then on). temperature: T below 0 C "
          "plus 'Temperature band'; ice saturation: S_c above 'Ice saturation'; strain: the norm "
          "sqrt(e:e) of the strain accumulated since the start (thermal strain out) above "
          "'Accumulated strain'; stress ratio: q / p of the effective stress above 'Stress "
          "ratio' (2D: p = -(s_xx + s_yy) / 2, q = sqrt(((s_xx - s_yy) / 2)^2 + s_xy^2)), or "
          "p <= 0; region: 'Region' nonzero at the point. Empty: no point is promoted.");
      prm.declare_entry("Temperature band",
                        "0.5",
                        Double(0),
                        "Degrees C above the freezing point (0 C) below which a point is promoted "
                        "(criterion temperature), so that its RVE exists before its pores freeze.");
      prm.declare_entry("Ice saturation",
                        "0.01",
                        Double(0, 1),
                        "S_c above which a point is promoted (criterion ice saturation). Explicit "
                        "heat conduction cools every point a little within a few steps, and any "
                        "cooling below 0 C forms some ice: 0 promotes the whole soil at once.");
      prm.declare_entry("Accumulated strain",
                        "1e-3",
                        Double(0),
                        "Norm of the accumulated strain above which a point is promoted "
                        "(criterion strain).");
      prm.declare_entry("Stress ratio",
                        "0.5",
                        Double(0),
                        "q / p above which a point is promoted (criterion stress ratio).");
      prm.declare_entry("Region",
                        "0",
                        dealii::Patterns::Anything(),
                        "Expression of x, y: a point where it is nonzero is promoted (criterion "
                        "region), e.g. 'x < 2 && y > 6'.");
      prm.declare_entry("Neighbourhood distance",
                        "0.5",
                        Double(0),
                        "A point is also promoted when a criterion fires at a point within this "
                        "distance (m), so that the RVE zone leads a moving front; 0: only where "
                        "a criterion fires.");
      prm.declare_entry("Drive strain per increment",
                        "1e-5",
                        Double(0),
                        "A promoted RVE is driven through its point's accumulated deformation in "
                        "equal increments of 'DEM RVE/Increment' whose largest component is at "
                        "most this (the DEM follows it as it follows an MPM step), then relaxed.");
      prm.declare_entry("Relaxation steps",
                        "100",
                        Integer(0),
                        "DEM steps at a fixed cell after the drive of a promoted RVE.");
      prm.declare_entry("Tangent DEM steps",
                        "100",
                        Integer(1),
                        "The continuum law of a point without its RVE is the elastic tangent of "
                        "its packing, measured with a strain of 1e-6 spread over this many DEM "
                        "steps and then relaxed as many (slow loading).");
      prm.declare_entry("Softening shear strain",
                        "0",
                        Double(0),
                        "0: the continuum law is linear (the tangent). Above 0: its shear "
                        "stiffness falls with the shear strain gamma accumulated since the start "
                        "as 1 / (1 + gamma / gamma_r) (a hyperbolic law), as a granular packing's "
                        "does, with gamma_r measured on the packing from its secant shear "
                        "stiffness at this strain (pure and simple shear, 1000 DEM steps per "
                        "1e-3, relaxed). It brings a point's stress nearer its packing's and "
                        "the stress jump at promotion down (doc/coupling.md), but it made the "
                        "heave of the Sec. 7 scene deviate more from the all-DEM run "
                        "(doc/freeze_thaw.md), so it is off by default.");
      prm.leave_subsection();
    }


    void
    PromotionParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Where needed");
      criteria.clear();
      for (const auto &name : dealii::Utilities::split_string_list(prm.get("Criteria")))
        criteria.push_back(name == "temperature"      ? Criterion::temperature
                           : name == "ice saturation" ? Criterion::ice_saturation
                           : name == "strain"         ? Criterion::strain
                           : name == "stress ratio"   ? Criterion::stress_ratio
                                                      : Criterion::region);
      temperature_band = prm.get_double("Temperature band");
      ice_saturation   = prm.get_double("Ice saturation");
      strain           = prm.get_double("Accumulated strain");
      stress_ratio     = prm.get_double("Stress ratio");
      region           = prm.get("Region");
      neighbourhood    = prm.get_double("Neighbourhood distance");
      drive_strain     = prm.get_double("Drive strain per increment");
      relaxation_steps = prm.get_integer("Relaxation steps");
      tangent_steps    = prm.get_integer("Tangent DEM steps");
      softening_strain = prm.get_double("Softening shear strain");
      prm.leave_subsection();
      // Parsed here, so that a bad region stops the run before a packing is prepared.
      Expression<2>(region, "DEM RVE/Where needed/Region");
      if (!(drive_strain > 0))
        throw InputError("Entry 'DEM RVE/Where needed/Drive strain per increment' must be "
                         "positive (have " +
                         std::to_string(drive_strain) + ").");
      if (softening_strain > 0.05)
        throw InputError("Entry 'DEM RVE/Where needed/Softening shear strain' must be at most "
                         "0.05 (a packing under its confining stress fails before; have " +
                         std::to_string(softening_strain) + "; 0: no softening).");
      if (!(ice_saturation < 1))
        throw InputError("Entry 'DEM RVE/Where needed/Ice saturation' must be below 1 (S_c "
                         "never exceeds 1; have " +
                         std::to_string(ice_saturation) + ").");
    }


    void
    DemRveParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("DEM RVE");
      PromotionParameters::declare_parameters(prm);
      {
        prm.enter_subsection("Contact");
        prm.declare_entry("Young's modulus",
                          "6e8",
                          Double(0),
                          "E_c0 of unfrozen grains (Pa); k_n = E_c r_harmonic (Eq. 42).");
        prm.declare_entry("Additional frozen modulus",
                          "3e9",
                          Double(0),
                          "Delta E_c^max (Pa): E_c = E_c0 + Delta E_c^max Phi(S_c) (Eq. 49).");
        prm.declare_entry("Stiffness ratio",
                          "0.8",
                          Double(0),
                          "k_t / k_n (Table 1's 'Poisson's ratio' nu_c).");
        prm.declare_entry("Friction coefficient",
                          "0.5",
                          Double(0),
                          "Coulomb friction mu (Eq. 44).");
        prm.declare_entry(
            "Local damping",
            "0.7",
            Double(0, 1),
            "Local non-viscous damping coefficient of the grains' fluctuating motion.");
        prm.declare_entry(
            "Thickness",
            "0.1",
            Double(0),
            "Out-of-plane thickness t (m) of the 2D RVE: V_RVE = A t in Eq. 53 and grain mass rho "
            "pi r^2 t. Calibrated to the paper's moduli in doc/dem.md.");
        prm.declare_entry("Grain density", "2650", Double(0), "Density of the grains (kg/m^3).");
        prm.declare_entry("Phi shape",
                          "2",
                          Double(0),
                          "Shape parameter m of Phi(S_c) = 1 - (1 - S_c^m)^m (Eq. 50).");
        prm.declare_entry("Normal bond strength",
                          "2e5",
                          Double(0),
                          "C_n0 (Pa): bond strength without ice (Eq. 48); tensile strength C_n "
                          "min(r_A, r_B)^2 (Eq. 46).");
        prm.declare_entry("Additional normal bond strength",
                          "5e7",
                          Double(0),
                          "Delta C_n^max (Pa) (Eq. 48).");
        prm.declare_entry("Tangential bond strength",
                          "2e5",
                          Double(0),
                          "C_t0 (Pa); shear strength mu f_n + C_t min(r_A, r_B)^2 (Eq. 47).");
        prm.declare_entry("Additional tangential bond strength",
                          "5e7",
                          Double(0),
                          "Delta C_t^max (Pa) (Eq. 48).");
        prm.declare_entry("Bond gap tolerance",
                          "0.05",
                          Double(0),
                          "Bonds form between grains whose gap is at most this fraction of their "
                          "harmonic radius.");
        prm.declare_entry("Bond formation saturation",
                          "1e-3",
                          Double(0, 1),
                          "Ice saturation S_c at and above which bonds form.");
        prm.declare_entry("Bond melting saturation",
                          "0",
                          Double(0, 1),
                          "Ice saturation S_c at and below which all bonds melt.");
        prm.declare_entry(
            "Time step safety factor",
            "0.2",
            Double(0, 1),
            "DEM time step = factor sqrt(m_min / k_max), k_max with the frozen modulus.");
        prm.declare_entry("Verlet skin",
                          "0.4",
                          Double(0),
                          "Verlet skin as a fraction of the smallest grain radius.");
        prm.declare_entry(
            "Ice volume in the grains",
            "1",
            Double(0, 1),
            "Fraction f of the pore ice volume that enlarges the grains (Eq. 45 with f (phi_0 + "
            "eps_v) S_c): 1 as printed, the grains take all the ice; 1 - rho_c / rho_l (0.083 "
            "with Table 2's densities) lets only the expansion of the water that froze push the "
            "grains apart (doc/design_decisions.md, 'Ice in the grains').");
        prm.leave_subsection();
      }
      {
        prm.enter_subsection("Packing");
        prm.declare_entry(
            "Packing file",
            "",
            dealii::Patterns::Anything(),
            "A prepared packing (Frost RVE state file) to load, or a comma-separated list of them: "
            "in an MPM scene the material point with id k then starts from packing k mod n of "
            "the n files (ids follow the cells and the points within them). Empty: prepare one "
            "as below.");
        prm.declare_entry("Save packing to",
                          "",
                          dealii::Patterns::Anything(),
                          "Save the prepared packing to this state file (empty: do not save). "
                          "Relative to the output directory.");
        prm.declare_entry("Number of grains", "400", Integer(2), "Grains of a prepared packing.");
        prm.declare_entry("Minimum radius",
                          "3e-3",
                          Double(0),
                          "Grain radii are uniform in [minimum, maximum] (m).");
        prm.declare_entry("Maximum radius",
                          "7e-3",
                          Double(0),
                          "Grain radii are uniform in [minimum, maximum] (m).");
        prm.declare_entry("Seed", "1", Integer(0), "Seed of the random packing.");
        prm.declare_entry("Number of packings",
                          "1",
                          Integer(1),
                          "Packings an MPM scene prepares when no packing file is given, with the "
                          "seeds Seed, Seed + 1, ...; the material point with id k starts from "
                          "packing k mod n, so that the scene averages over the spread of the "
                          "packings' moduli (doc/dem.md).");
        prm.declare_entry("Target pressure",
                          "1e5",
                          Double(0),
                          "Mean compressive stress of the prepared packing (Pa).");
        prm.declare_entry("Equilibrium tolerance",
                          "1e-4",
                          Double(0),
                          "An MPM scene brings the packing its points start from to the isotropic "
                          "target pressure in every stress component, to this fraction of it, "
                          "before the RVEs are copied (so that the surcharge balances them "
                          "exactly); 0: use the packing as prepared or loaded.");
        prm.declare_entry("Compaction friction",
                          "0.08",
                          Double(0),
                          "Friction during compaction; lower gives denser packings.");
        prm.declare_entry("Initial solid fraction",
                          "0.4",
                          Double(0.01, 0.6),
                          "Solid fraction of the random gas the compaction starts from.");
        prm.leave_subsection();
      }
      {
        prm.enter_subsection("Increment");
        prm.declare_entry(
            "DEM steps per increment",
            "1",
            Integer(1),
            "DEM steps a macroscale increment is spread over (1 as in the paper, Sec. 4.3).");
        prm.declare_entry("Relaxation steps",
                          "0",
                          Integer(0),
                          "Further DEM steps at a fixed cell after each increment.");
        prm.declare_entry(
            "Thermal strain",
            "in-plane",
            Selection("in-plane|plane strain"),
            "The thermal strain taken out of an increment before the RVE sees it (Eq. 51): "
            "in-plane, beta_s dT I in the RVE's plane as printed; or plane strain, scaled by "
            "(3 lambda + 2 G) / (2 lambda + 2 G) with 'Material/Lame lambda' and 'Shear "
            "modulus' (the moduli the RVE is calibrated to), so that a 2D RVE carries the thermal "
            "stress (3 lambda + 2 G) beta_s dT of a plane-strain soil whose out-of-plane "
            "expansion is held (doc/coupling.md).");
        prm.leave_subsection();
      }
      {
        prm.enter_subsection("Failure");
        prm.declare_entry("Action",
                          "stop",
                          Selection("stop|keep last stress"),
                          "What a scene does when the RVE of a material point fails: stop (write a "
                          "checkpoint, name the point, the time and the reason, exit with an "
                          "error), or keep last stress (the point keeps the stress of its last "
                          "healthy increment and its RVE is no longer run; the run reports how "
                          "many RVEs failed).");
        prm.declare_entry("Maximum unbalanced force",
                          "1",
                          Double(0),
                          "Mean net force on a grain over mean contact force above which an RVE "
                          "increment counts as unsettled.");
        prm.declare_entry("Unsettled increments",
                          "1000",
                          Integer(1),
                          "Consecutive unsettled increments after which the RVE has failed.");
        prm.declare_entry("Minimum volume ratio",
                          "0.5",
                          Double(0),
                          "Smallest det F of the periodic cell; below it the cell has collapsed.");
        prm.declare_entry("Maximum volume ratio",
                          "2",
                          Double(1),
                          "Largest det F of the periodic cell; above it the packing has fallen "
                          "apart.");
        prm.declare_entry("Maximum step displacement",
                          "0.5",
                          Double(0),
                          "Largest displacement of a grain in one DEM step, as a fraction of its "
                          "radius; a faster grain escapes through its neighbours.");
        prm.leave_subsection();
      }
      prm.leave_subsection();
    }


    void
    DemRveParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("DEM RVE");
      where_needed.parse_parameters(prm);
      {
        prm.enter_subsection("Contact");
        auto &c                = contact;
        c.bond_law.E_c0        = prm.get_double("Young's modulus");
        c.bond_law.dE_c_max    = prm.get_double("Additional frozen modulus");
        c.stiffness_ratio      = prm.get_double("Stiffness ratio");
        c.friction             = prm.get_double("Friction coefficient");
        c.local_damping        = prm.get_double("Local damping");
        c.thickness            = prm.get_double("Thickness");
        c.grain_density        = prm.get_double("Grain density");
        c.bond_law.m           = prm.get_double("Phi shape");
        c.bond_law.C_n0        = prm.get_double("Normal bond strength");
        c.bond_law.dC_n_max    = prm.get_double("Additional normal bond strength");
        c.bond_law.C_t0        = prm.get_double("Tangential bond strength");
        c.bond_law.dC_t_max    = prm.get_double("Additional tangential bond strength");
        c.bond_gap_tolerance   = prm.get_double("Bond gap tolerance");
        c.formation_saturation = prm.get_double("Bond formation saturation");
        c.melting_saturation   = prm.get_double("Bond melting saturation");
        c.time_step_safety     = prm.get_double("Time step safety factor");
        c.verlet_skin          = prm.get_double("Verlet skin");
        c.ice_volume_factor    = prm.get_double("Ice volume in the grains");
        prm.leave_subsection();
      }
      {
        prm.enter_subsection("Packing");
        packing_file                   = prm.get("Packing file");
        save_packing_file              = prm.get("Save packing to");
        packing.n_grains               = prm.get_integer("Number of grains");
        packing.r_min                  = prm.get_double("Minimum radius");
        packing.r_max                  = prm.get_double("Maximum radius");
        packing.seed                   = prm.get_integer("Seed");
        n_packings                     = prm.get_integer("Number of packings");
        packing.target_pressure        = prm.get_double("Target pressure");
        equilibrium_tolerance          = prm.get_double("Equilibrium tolerance");
        packing.compaction_friction    = prm.get_double("Compaction friction");
        packing.initial_solid_fraction = prm.get_double("Initial solid fraction");
        prm.leave_subsection();
      }
      {
        prm.enter_subsection("Increment");
        increment.steps            = prm.get_integer("DEM steps per increment");
        increment.relaxation_steps = prm.get_integer("Relaxation steps");
        plane_strain_thermal       = prm.get("Thermal strain") == "plane strain";
        prm.leave_subsection();
      }
      {
        prm.enter_subsection("Failure");
        failure_action =
            prm.get("Action") == "stop" ? FailureAction::stop : FailureAction::keep_last_stress;
        health.max_unbalanced_force  = prm.get_double("Maximum unbalanced force");
        health.unsettled_increments  = prm.get_integer("Unsettled increments");
        health.min_volume_ratio      = prm.get_double("Minimum volume ratio");
        health.max_volume_ratio      = prm.get_double("Maximum volume ratio");
        health.max_step_displacement = prm.get_double("Maximum step displacement");
        prm.leave_subsection();
        if (!(health.min_volume_ratio < 1))
          throw InputError("Entry 'DEM RVE/Failure/Minimum volume ratio' = " +
                           std::to_string(health.min_volume_ratio) +
                           " must be below 1 (a prepared packing has det F = 1).");
      }
      prm.leave_subsection();

      if (!(contact.thickness > 0) || !(contact.grain_density > 0) || !(contact.bond_law.E_c0 > 0))
        throw InputError("Subsection 'DEM RVE/Contact': 'Thickness', 'Grain density' and "
                         "'Young's modulus' must be positive.");
      if (!(packing.r_min > 0) || packing.r_max < packing.r_min)
        throw InputError("Subsection 'DEM RVE/Packing': need 0 < 'Minimum radius' <= 'Maximum "
                         "radius' (have " +
                         std::to_string(packing.r_min) + " and " + std::to_string(packing.r_max) +
                         ").");
      if (!(packing.target_pressure > 0))
        throw InputError("Entry 'DEM RVE/Packing/Target pressure' must be positive (Pa).");
      if (contact.melting_saturation >= contact.formation_saturation)
        throw InputError("Subsection 'DEM RVE/Contact': 'Bond melting saturation' must be below "
                         "'Bond formation saturation'.");
    }

    std::vector<std::string>
    DemRveParameters::packing_files() const
    {
      std::vector<std::string> files;
      for (const auto &f : dealii::Utilities::split_string_list(packing_file, ','))
        if (!f.empty())
          files.push_back(f);
      return files;
    }


    void
    check_packing(const dem::RveState &packing, const std::string &what, const std::string &where)
    {
      // A packing whose grains reach across its cell would stop the first DEM step, after the
      // output began: a trial neighbour search refuses it now.
      dem::RveState trial = packing;
      try
      {
        dem::NeighborSearch().rebuild(trial);
      }
      catch (const std::runtime_error &e)
      {
        throw InputError(what + " cannot be used: " + e.what() + where + ".");
      }
      // Grains that overlap heavily: a prepared packing's overlaps are a few thousandths of a
      // radius. With radii scaled by 1.3 the 100-grain packing had a porosity of -0.39 and ran to
      // a mean stress of -4e11 Pa without a word; grains of 1e-5 m, too soft for 100 kPa (their
      // contact stiffness is E r), compacted to a porosity of -1.9 (doc/extremes.md).
      const auto &g          = trial.grains;
      const auto &H          = trial.cell;
      double      grain_area = 0, worst = 0;
      for (std::size_t k = 0; k < g.size(); ++k)
        grain_area += M_PI * g.r[k] * g.r[k];
      for (const auto &pair : trial.pairs)
      {
        const double ds_x = g.sx[pair.j] - g.sx[pair.i] + pair.image_x,
                     ds_y = g.sy[pair.j] - g.sy[pair.i] + pair.image_y;
        const double d    = std::hypot(H.xx * ds_x + H.xy * ds_y, H.yx * ds_x + H.yy * ds_y);
        worst =
            std::max(worst, (g.r[pair.i] + g.r[pair.j] - d) / std::min(g.r[pair.i], g.r[pair.j]));
      }
      const double porosity = 1 - grain_area / std::abs(H.determinant());
      if (!(porosity > 0) || worst > 0.25)
      {
        char text[400];
        std::snprintf(text,
                      sizeof(text),
                      " cannot be used: its grains overlap heavily (porosity %.4g, largest overlap "
                      "%.3g of the smaller radius). Allowed: a porosity above 0 and overlaps up "
                      "to 0.25 of the smaller radius; grains too soft for the target pressure "
                      "(the contact stiffness is Young's modulus times the radius) overlap so",
                      porosity,
                      worst);
        throw InputError(what + text + where + ".");
      }
    }


    dem::RveState
    load_packing(const DemRveParameters &parameters, const std::string &file)
    {
      dem::RveState packing;
      try
      {
        packing = dem::load_state(file);
      }
      catch (const dem::StateFileError &e)
      {
        throw InputError(std::string(e.what()) + " (entry 'DEM RVE/Packing/Packing file')");
      }
      // Stresses of a prepared packing hold for its own thickness and grain density only.
      const auto &saved = packing.parameters;
      if (saved.thickness != parameters.contact.thickness ||
          saved.grain_density != parameters.contact.grain_density)
        throw InputError("The packing '" + file +
                         "' was prepared with 'Thickness' = " + std::to_string(saved.thickness) +
                         " and 'Grain density' = " + std::to_string(saved.grain_density) +
                         "; subsection 'DEM RVE/Contact' asks for " +
                         std::to_string(parameters.contact.thickness) + " and " +
                         std::to_string(parameters.contact.grain_density) +
                         ". Use the same values, or prepare a new packing.");
      check_packing(packing,
                    "The packing '" + file + "'",
                    " (entry 'DEM RVE/Packing/Packing file')");
      return packing;
    }


    dem::RveState
    load_packing(const DemRveParameters &parameters)
    {
      const auto files = parameters.packing_files();
      if (files.size() != 1)
        throw InputError("Entry 'DEM RVE/Packing/Packing file' names " +
                         std::to_string(files.size()) +
                         " files; the RVE laboratory tests one packing.");
      return load_packing(parameters, files[0]);
    }
  } // namespace physics
} // namespace frost
