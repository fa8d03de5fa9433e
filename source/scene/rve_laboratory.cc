#include <frost/base/input_error.h>
#include <frost/dem/fabric.h>
#include <frost/dem/ice_bond_law.h>
#include <frost/dem/packing.h>
#include <frost/dem/rve.h>
#include <frost/dem/state_file.h>
#include <frost/scene/rve_laboratory.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace frost
{
  void
  RveLaboratoryParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("RVE laboratory");
    prm.declare_entry("Test",
                      "oedometer",
                      Selection("none|oedometer|biaxial|isotropic"),
                      "The loading after preparation and freezing: none (prepare, freeze and save "
                      "only), oedometer (lateral strain zero), biaxial (lateral stress held at the "
                      "confining pressure), isotropic (equal strains).");
    prm.declare_entry("Ice saturation",
                      "0",
                      Double(0, 1),
                      "S_c reached in the freezing stage before loading (0: no freezing stage).");
    prm.declare_entry("Freezing increments",
                      "100",
                      Integer(1),
                      "Increments over which S_c rises from 0 to its final value, at constant "
                      "confining pressure (and falls back in a thaw). Raised, with a line that "
                      "says so, where the grains' growth per increment would exceed the strain "
                      "that unloads the packing (confining pressure / measured modulus).");
    prm.declare_entry(
        "Freezing condition",
        "constant pressure",
        Selection("constant pressure|constant volume"),
        "Freeze holding the confining pressure (the RVE heaves: with Eq. 45 a packing "
        "keeping its solid fraction expands by eps_v = phi_0 S_c / (1 - phi_0 - "
        "S_c), without bound as S_c approaches 1 - phi_0), or in a fixed cell (the "
        "pressure rises; the loading then holds the frozen lateral stress).");
    prm.declare_entry("Thaw",
                      "false",
                      Bool(),
                      "After freezing (and loading), thaw: S_c falls back to 0 over 'Freezing "
                      "increments' under the freezing condition, the grains shrink back (Eq. 45) "
                      "and the bonds melt (rows 'thawing' of rve_test.csv).");
    prm.declare_entry("Confining pressure",
                      "1e5",
                      Double(0),
                      "Compressive stress (Pa) held during freezing and, in the biaxial test, on "
                      "the lateral faces.");
    prm.declare_entry("Strain increment",
                      "1e-5",
                      Double(0),
                      "Axial compressive strain per increment of the loading stage.");
    prm.declare_entry("Final strain",
                      "1e-3",
                      Double(0),
                      "Axial compressive strain at which the "
                      "loading stage ends.");
    prm.declare_entry("Output every",
                      "10",
                      Integer(1),
                      "Write a row of rve_test.csv every this "
                      "many increments.");
    prm.declare_entry("Snapshots",
                      "true",
                      Bool(),
                      "Write grains and contacts (CSV) before and after loading, for force-chain "
                      "and rose-diagram plots.");
    prm.leave_subsection();
  }


  void
  RveLaboratoryParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("RVE laboratory");
    const std::string t      = prm.get("Test");
    test                     = t == "none"        ? Test::none
                               : t == "oedometer" ? Test::oedometer
                               : t == "biaxial"   ? Test::biaxial
                                                  : Test::isotropic;
    ice_saturation           = prm.get_double("Ice saturation");
    freezing_increments      = prm.get_integer("Freezing increments");
    confining_pressure       = prm.get_double("Confining pressure");
    constant_volume_freezing = prm.get("Freezing condition") == "constant volume";
    thaw                     = prm.get_bool("Thaw");
    strain_increment         = prm.get_double("Strain increment");
    final_strain             = prm.get_double("Final strain");
    output_every             = prm.get_integer("Output every");
    snapshots                = prm.get_bool("Snapshots");
    prm.leave_subsection();
    if (!(confining_pressure > 0))
      throw InputError("Entry 'RVE laboratory/Confining pressure' must be positive (Pa).");
    if (test != Test::none && strain_increment > 0 && final_strain / strain_increment > 1e7)
      throw InputError("Entries 'RVE laboratory/Final strain' and 'Strain increment': more than "
                       "1e7 increments; choose a larger increment.");
    if (test != Test::none && !(strain_increment > 0))
      throw InputError("Entry 'RVE laboratory/Strain increment' must be positive for a loading "
                       "test.");
  }


  void
  RveLaboratory::declare_parameters(dealii::ParameterHandler &prm)
  {
    RveLaboratoryParameters::declare_parameters(prm);
    physics::DemRveParameters::declare_parameters(prm);
  }


  namespace
  {
    /// Freezing at constant pressure heaves the RVE by phi_0 S_c / (1 - phi_0 - S_c) (Eq. 45 with
    /// the solid fraction kept), which has no bound near S_c = 1 - phi_0.
    void
    check_freezing_target(const RveLaboratoryParameters &lab, const double phi_0)
    {
      if (lab.ice_saturation > 0 && !lab.constant_volume_freezing &&
          lab.ice_saturation > 0.8 * (1 - phi_0))
        throw InputError(
            "Entry 'RVE laboratory/Ice saturation' = " + std::to_string(lab.ice_saturation) +
            " cannot be reached at constant pressure: with Eq. 45 the RVE would heave "
            "by phi_0 S_c / (1 - phi_0 - S_c), without bound near S_c = 1 - phi_0 = " +
            std::to_string(1 - phi_0) +
            ". Allowed: S_c <= 0.8 (1 - phi_0), or 'Freezing condition = constant "
            "volume'.");
    }
  } // namespace


  RveLaboratory::RveLaboratory(dealii::ParameterHandler &prm, MPI_Comm comm)
      : comm(comm)
  {
    lab.parse_parameters(prm);
    rve_parameters.parse_parameters(prm);
    output_parameters.parse_parameters(prm);
    if (!rve_parameters.packing_file.empty())
    {
      loaded_packing = physics::load_packing(rve_parameters);
      have_packing   = true;
      check_freezing_target(lab, loaded_packing.initial_porosity);
    }
  }


  namespace
  {
    /// Small-strain tensor of the cell since the prepared packing: sym(F) - I.
    dem::Mat2
    small_strain(const dem::Rve &rve)
    {
      const dem::Mat2 F = rve.deformation_gradient();
      const double    s = 0.5 * (F.xy + F.yx);
      return {F.xx - 1, s, s, F.yy - 1};
    }

    /// Least-squares slope of y against x.
    double
    slope(const std::vector<double> &x, const std::vector<double> &y)
    {
      const double n  = x.size();
      double       mx = 0, my = 0, sxx = 0, sxy = 0;
      for (std::size_t k = 0; k < x.size(); ++k)
      {
        mx += x[k] / n;
        my += y[k] / n;
      }
      for (std::size_t k = 0; k < x.size(); ++k)
      {
        sxx += (x[k] - mx) * (x[k] - mx);
        sxy += (x[k] - mx) * (y[k] - my);
      }
      return sxx > 0 ? sxy / sxx : 0.0;
    }
  } // namespace


  namespace
  {
    /// One run of the laboratory: the RVE under test, its results file, and the servo control of
    /// the confining stress. Each stage of the test is a member.
    class LaboratoryTest
    {
    public:
      LaboratoryTest(const RveLaboratoryParameters   &lab,
                     const physics::DemRveParameters &rve_parameters,
                     const OutputParameters          &output_parameters,
                     dem::RveState                    state,
                     dealii::ConditionalOStream      &pcout)
          : lab(lab)
          , rve_parameters(rve_parameters)
          , output_parameters(output_parameters)
          , pcout(pcout)
          , dir(output_parameters.directory + "/")
          , rve(without_time_step(std::move(state)))
          , control(rve_parameters.increment)
          , confining(lab.confining_pressure)
          , tolerance(0.01 * lab.confining_pressure)
      {
        // The test runs with the contact law of the parameter file (a packing is prepared
        // frictional, the bonds are switched on for the test, as in the paper's Sec. 7).
        rve.set_parameters(rve_parameters.contact);
        // The pressure controller's first moduli are measured on the prepared packing: a guess
        // from the contact law alone (0.005 E / t) holds for the calibrated grains of a few mm
        // but is 26 times too soft for grains of 1 m, whose controller then overshot by a strain
        // that opened every contact, and no bond survived the freezing (doc/extremes.md).
        K_start = 0.005 * rve.contact_law().youngs_modulus / rve_parameters.contact.thickness;
        measure_moduli();
        K_start = std::max(K[0], K[1]); // the secants' bounds follow the measured moduli
        const dem::RveResult r = rve.result();
        std::snprintf(line,
                      sizeof(line),
                      "Prepared RVE: porosity %.4f, mean stress %.4e Pa, coordination %.3f, DEM "
                      "time step %.3e s\n",
                      r.porosity,
                      r.mean_stress,
                      r.coordination,
                      rve.time_step());
        pcout << line;
        csv.open(dir + "rve_test.csv");
        csv << "stage,increment,S_c,eps_xx,eps_yy,eps_xy,eps_v,eps_d,sxx,syy,sxy,sigma_v,sigma_d,"
               "porosity,coordination,bonds,formed,broken_tension,broken_shear,melted,unbalanced,"
               "dem_steps\n";
        result = rve.result();
        write_row("prepared", 0);
        check_freezing_target(lab, rve.state().initial_porosity);
      }

      /// The increments of a change of S_c from @p S_from to @p S_to: those of the parameter
      /// file, or more if the grains' growth would outrun the packing's stiffness (says so).
      unsigned int
      increments(const char *stage, double S_from, double S_to);

      /// 2. Freezing at constant confining pressure (or constant volume).
      void
      freeze();

      /// 3. Loading: oedometer, biaxial or isotropic, with the fitted moduli or peak strength.
      void
      load();

      /// 4. Thawing: S_c back to 0 under the freezing condition; the bonds melt.
      void
      thaw();

      /// Contacts, fabric anisotropy and DEM steps of the final state.
      void
      report_final_state();

      void
      write_snapshot(const std::string &name) const
      {
        if (lab.snapshots)
          dem::write_snapshot(rve.state(), rve.contact_law(), dir + name);
      }

    private:
      /// The packing with its DEM time step cleared: the RVE sets it from the test's law.
      static dem::RveState
      without_time_step(dem::RveState state)
      {
        state.time_step = 0;
        return state;
      }

      /**
       * K[0], K[1]: the secant moduli of the prepared RVE for a compression of 1e-6 along x and
       * y, measured on copies less the drift (dem::secant_stiffness, once for both). 1e-6 is far
       * below the strain that unloads a contact of any packing the checks admit (sigma / M,
       * 1.3e-4 for grains of 1 m under 100 kPa). The guess K_start where the packing does not
       * stiffen.
       */
      void
      measure_moduli()
      {
        const auto C =
            dem::secant_stiffness(rve.state(), rve.state().ice_saturation, 1e-6, control);
        for (unsigned int c = 0; c < 2; ++c)
          K[c] = C[c][c] > 0 ? C[c][c] : K_start;
      }

      /// One row of rve_test.csv for the current result.
      void
      write_row(const char *stage, unsigned int increment);

      /**
       * Servo control of the stress components xx (and yy) towards -p (tension positive): strain
       * corrections from a secant stiffness of each component, started from the contact modulus
       * (doc/dem.md: M is about 0.004 E_c / t) and updated from the response to each
       * correction. Returns the iterations taken.
       */
      unsigned int
      hold_pressure(double S, bool both, unsigned int max_iterations);

      const RveLaboratoryParameters   &lab;
      const physics::DemRveParameters &rve_parameters;
      const OutputParameters          &output_parameters;
      dealii::ConditionalOStream      &pcout;
      const std::string                dir;
      dem::Rve                         rve;
      const dem::IncrementControl      control;
      /// The confining pressure: the frozen state's, after constant-volume freezing.
      double         confining;
      const double   tolerance;
      double         K_start = 0, K[2] = {0, 0};
      std::ofstream  csv;
      dem::RveResult result;
      char           line[400];
    };


    void
    LaboratoryTest::write_row(const char *stage, const unsigned int increment)
    {
      const dem::RveResult &r = result;
      const dem::Mat2       e = small_strain(rve);
      std::snprintf(
          line,
          sizeof(line),
          "%s,%u,%.6g,%.8e,%.8e,%.8e,%.8e,%.8e,%.8e,%.8e,%.8e,%.8e,%.8e,%.6f,%.4f,%u,%llu,"
          "%llu,%llu,%llu,%.4e,%llu\n",
          stage,
          increment,
          rve.state().ice_saturation,
          e.xx,
          e.yy,
          e.xy,
          dem::volumetric_strain(e),
          dem::deviatoric_strain(e),
          r.stress.xx,
          r.stress.yy,
          r.stress.xy,
          r.mean_stress,
          r.deviatoric_stress,
          r.porosity,
          r.coordination,
          r.n_bonds,
          (unsigned long long)r.bonds.formed,
          (unsigned long long)r.bonds.broken_tension,
          (unsigned long long)r.bonds.broken_shear,
          (unsigned long long)r.bonds.melted,
          r.unbalanced_force,
          (unsigned long long)r.n_steps);
      csv << line;
    }


    unsigned int
    LaboratoryTest::hold_pressure(const double       S,
                                  const bool         both,
                                  const unsigned int max_iterations)
    {
      dem::RveResult &r  = result;
      unsigned int    it = 0;
      for (; it < max_iterations; ++it)
      {
        const double err[2] = {r.stress.xx + confining, both ? r.stress.yy + confining : 0.0};
        if (std::abs(err[0]) < std::max(tolerance, 0.01 * confining) &&
            std::abs(err[1]) < std::max(tolerance, 0.01 * confining))
          break;
        double de[2];
        for (int c = 0; c < 2; ++c)
          de[c] = std::clamp(-0.7 * err[c] / K[c], -5e-3, 5e-3);
        const double before[2] = {r.stress.xx, r.stress.yy};
        r                      = rve.apply(dem::Mat2{de[0], 0, 0, de[1]}, S, control);
        const double after[2]  = {r.stress.xx, r.stress.yy};
        for (int c = 0; c < (both ? 2 : 1); ++c)
          if (std::abs(de[c]) > 0)
          {
            const double secant = (after[c] - before[c]) / de[c];
            if (secant > 0)
              K[c] = std::clamp(secant, 1e-3 * K_start, 10 * K_start);
          }
      }
      return it;
    }


    unsigned int
    LaboratoryTest::increments(const char *stage, const double S_from, const double S_to)
    {
      // The grains' areal growth with ice (Eq. 45 at the prepared volume) must not outrun, in one
      // increment, the strain sigma / K that unloads the packing's contacts: a packing stiff for
      // its pressure (grains of 1 m: sigma / K = 5e-5) would otherwise be overloaded by the growth
      // and blown apart by the controller's relief, and lose its bonds.
      const dem::RveState &st = rve.state();
      const double         f  = st.parameters.ice_volume_factor;
      const double         g =
          std::abs(std::pow(dem::equivalent_radius(1, st.initial_porosity, 0, S_to, f), 2) -
                   std::pow(dem::equivalent_radius(1, st.initial_porosity, 0, S_from, f), 2));
      const double unload = confining / K_start;
      // Without a finite strain scale there is nothing to keep below (the entries' checks admit
      // only a positive confining pressure, and the moduli are measured positive).
      if (!(unload > 0) || !std::isfinite(g / unload))
        return lab.freezing_increments;
      const unsigned int needed =
          static_cast<unsigned int>(std::min(std::ceil(g / unload), 2e9)); // the line below says it
      if (needed <= lab.freezing_increments)
        return lab.freezing_increments;
      std::snprintf(line,
                    sizeof(line),
                    "%s in %u increments instead of %u: the grains' growth per increment (%.3e) is "
                    "kept below the strain that unloads the packing (sigma / K = %.3e)\n",
                    stage,
                    needed,
                    lab.freezing_increments,
                    g / needed,
                    unload);
      pcout << line;
      return needed;
    }


    void
    LaboratoryTest::freeze()
    {
      dem::RveResult    &r = result;
      const unsigned int n = increments("Freezing", 0, lab.ice_saturation);
      for (unsigned int k = 1; k <= n; ++k)
      {
        const double S = lab.ice_saturation * k / n;
        r              = rve.apply(dem::Mat2{}, S, control);
        if (!lab.constant_volume_freezing)
          hold_pressure(S, true, 50);
        if (k % lab.output_every == 0 || k == n)
          write_row("freezing", k);
      }
      if (lab.constant_volume_freezing)
        confining = -r.stress.xx; // the lateral stress of the frozen state is held from now on
      else
        write_row("frozen", hold_pressure(lab.ice_saturation, true, 20 * n));
      std::snprintf(line,
                    sizeof(line),
                    "Frozen to S_c = %.3f: eps_v %.4e, mean stress %.4e Pa, %u bonds; lateral "
                    "stress held during loading %.4e Pa\n",
                    lab.ice_saturation,
                    dem::volumetric_strain(small_strain(rve)),
                    r.mean_stress,
                    r.n_bonds,
                    -confining);
      pcout << line;
    }


    void
    LaboratoryTest::load()
    {
      dem::RveResult     &r  = result;
      const unsigned int  n  = std::ceil(lab.final_strain / lab.strain_increment - 1e-9);
      const double        de = lab.strain_increment;
      const dem::Mat2     e0 = small_strain(rve);
      const dem::Mat2     s0 = r.stress;
      std::vector<double> ey{0.0}, sy{0.0}, sx{0.0}; // the loading curve from its origin
      double              peak = r.deviatoric_stress, peak_strain = 0;
      for (unsigned int k = 1; k <= n; ++k)
      {
        dem::Mat2 grad_u{0, 0, 0, -de};
        if (lab.test == RveLaboratoryParameters::Test::isotropic)
          grad_u.xx = -de;
        r = rve.apply(grad_u, lab.ice_saturation, control);
        if (lab.test == RveLaboratoryParameters::Test::biaxial)
          hold_pressure(lab.ice_saturation, false, 50);
        const dem::Mat2 e = small_strain(rve);
        ey.push_back(e.yy - e0.yy);
        sy.push_back(r.stress.yy - s0.yy);
        sx.push_back(r.stress.xx - s0.xx);
        if (r.deviatoric_stress > peak)
        {
          peak        = r.deviatoric_stress;
          peak_strain = -(e.yy - e0.yy);
        }
        if (k % lab.output_every == 0 || k == n)
          write_row("loading", k);
        if (output_parameters.progress && k % std::max(1u, n / 10) == 0)
        {
          std::snprintf(line,
                        sizeof(line),
                        "  loading increment %u of %u: sigma_v %.4e Pa, "
                        "sigma_d %.4e Pa, bonds %u\n",
                        k,
                        n,
                        r.mean_stress,
                        r.deviatoric_stress,
                        r.n_bonds);
          pcout << line;
        }
      }

      std::ofstream summary(dir + "rve_summary.txt");
      if (lab.test == RveLaboratoryParameters::Test::oedometer)
        std::snprintf(line,
                      sizeof(line),
                      "Oedometer: constrained modulus M = %.4e Pa, lambda = %.4e Pa "
                      "(least-squares slopes of sigma_yy and sigma_xx against eps_yy)\n",
                      slope(ey, sy),
                      slope(ey, sx));
      else if (lab.test == RveLaboratoryParameters::Test::biaxial)
        std::snprintf(line,
                      sizeof(line),
                      "Biaxial: peak deviatoric stress %.4e Pa at axial strain %.4e; bonds "
                      "broken %llu in tension, %llu in shear; %u intact\n",
                      peak,
                      peak_strain,
                      (unsigned long long)r.bonds.broken_tension,
                      (unsigned long long)r.bonds.broken_shear,
                      r.n_bonds);
      else
        std::snprintf(line,
                      sizeof(line),
                      "Isotropic: bulk modulus (d sigma_v / d eps_v) %.4e Pa\n",
                      0.5 * (slope(ey, sy) + slope(ey, sx)) / 2);
      pcout << line;
      summary << line;
      write_snapshot("rve_after_loading");
    }


    void
    LaboratoryTest::thaw()
    {
      dem::RveResult    &r  = result;
      const double       S0 = rve.state().ice_saturation;
      const unsigned int n  = increments("Thawing", S0, 0);
      for (unsigned int k = 1; k <= n; ++k)
      {
        const double S = S0 * (n - k) / n;
        r              = rve.apply(dem::Mat2{}, S, control);
        if (!lab.constant_volume_freezing)
          hold_pressure(S, true, 50);
        if (k % lab.output_every == 0 || k == n)
          write_row("thawing", k);
      }
      std::snprintf(line,
                    sizeof(line),
                    "Thawed to S_c = 0: eps_v %.4e, mean stress %.4e Pa, %u bonds intact, %llu "
                    "formed, %llu melted, %llu broken\n",
                    dem::volumetric_strain(small_strain(rve)),
                    r.mean_stress,
                    r.n_bonds,
                    (unsigned long long)r.bonds.formed,
                    (unsigned long long)r.bonds.melted,
                    (unsigned long long)(r.bonds.broken_tension + r.bonds.broken_shear));
      pcout << line;
    }


    void
    LaboratoryTest::report_final_state()
    {
      const dem::Fabric f = dem::contact_fabric(rve.state());
      std::snprintf(line,
                    sizeof(line),
                    "Final state: %u contacts, fabric anisotropy a = %.4f at theta_a = %.2f deg, "
                    "%llu DEM steps\n",
                    f.n_contacts,
                    f.anisotropy,
                    f.principal_direction * 180 / M_PI,
                    (unsigned long long)rve.state().n_steps);
      pcout << line;
    }
  } // namespace


  void
  RveLaboratory::run()
  {
    prepare_output_directory(output_parameters, comm);
    if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
      return;

    dealii::ConditionalOStream pcout(std::cout, true);
    dealii::TimerOutput        timer(pcout,
                              output_parameters.timer_summary ? dealii::TimerOutput::summary
                                                                     : dealii::TimerOutput::never,
                              dealii::TimerOutput::wall_times);
    const std::string          dir = output_parameters.directory + "/";

    // 1. The packing.
    dem::RveState state;
    {
      dealii::TimerOutput::Scope t(timer, "packing");
      if (have_packing)
        state = loaded_packing;
      else
      {
        state = dem::generate_random_packing(rve_parameters.packing, rve_parameters.contact);
        std::ostringstream log;
        const auto         steps = dem::compact_isotropically(state,
                                                      rve_parameters.packing,
                                                      output_parameters.progress ? &log : nullptr);
        pcout << log.str();
        char line[200];
        std::snprintf(line,
                      sizeof(line),
                      "Packing: %u grains compacted in %lu DEM steps\n",
                      static_cast<unsigned int>(state.grains.size()),
                      steps);
        pcout << line;
        physics::check_packing(state,
                               "The prepared packing",
                               " (subsections 'DEM RVE/Packing' and 'DEM RVE/Contact')");
      }
      if (!rve_parameters.save_packing_file.empty())
        dem::save_state(state, dir + rve_parameters.save_packing_file);
    }
    LaboratoryTest test(lab, rve_parameters, output_parameters, std::move(state), pcout);
    if (lab.ice_saturation > 0)
    {
      dealii::TimerOutput::Scope t(timer, "freezing");
      test.freeze();
    }
    test.write_snapshot("rve_before_loading");
    if (lab.test != RveLaboratoryParameters::Test::none)
    {
      dealii::TimerOutput::Scope t(timer, "loading");
      test.load();
    }
    if (lab.thaw && lab.ice_saturation > 0)
    {
      dealii::TimerOutput::Scope t(timer, "thawing");
      test.thaw();
    }
    test.report_final_state();
  }
} // namespace frost
