// Verification of Frost's heat step with phase change against the independent enthalpy
// reference (contrib/reference/freezing_reference.h): a soil column frozen or thawed from its top
// (tests/mpm/freezing_column.h). Prints, per sample time, the largest temperature error over the
// points and the freezing front (S_l = 1/2) of both.
//
//   freezing_verification [key=value ...]
//     h=0.2 columns=1 ppc=2 T0=0 top=-5 sine=0 transfer=APIC|FLIP|PIC shape=GIMP|standard
//     form=enthalpy|apparent (the latent heat form)
//     dt=1e-4 times=0.05,0.1,0.2,0.5 P0=1e5 lambda=0.4 latent=334e3 reference_cells=450 H=9
//     neumann=0|1 (the Neumann solution next to both)
//     phase_change=1 flip=F (FLIP fraction, for transfer=FLIP)
//     scene=line_source h_reference=0.1 (the thermal part of Sec. 7 in 2D; h, dt, times, and the
//       adaptive keys below)
//     profile=FILE (the points of the first column against the reference, at every time)
//     energy=1: columns 9-11, the energy gained since t = 0 (J/m^2) by the points and by the
//       reference, and the part of the points' that came with adaptations (not with scene=)
//     levels=N (adaptive refinement up to N levels below h, following the front: S_c band and
//       temperature gradient above gradient=G C/m, every interval=K steps;
//       band=LO,HI: the S_c band (0.02,0.98); merge=1: 'Merge points'; fixed=0: the top cells not
//       kept at the finest level, 'Refine at fixed temperatures'); region=EXPR: refine where the
//       expression of x, y is nonzero as well; front=0: by the region alone)
//
// Columns: t, the largest error, the fronts of Frost and of the reference; 5-8: cells, points,
// point-steps so far, wall seconds of Frost's steps and adaptations so far; then those of
// energy=1 and of neumann=1, in this order.
//
// It asserts nothing (a benchmark); the tests in tests/mpm check the bounds.
#include <array>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "../../tests/mpm/freezing_column.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::map<std::string, std::string>       args;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a  = argv[i];
    const auto        eq = a.find('=');
    if (eq == std::string::npos)
    {
      std::fprintf(stderr, "freezing_verification: '%s' is not key=value\n", a.c_str());
      return 2;
    }
    args[a.substr(0, eq)] = a.substr(eq + 1);
  }
  const auto get = [&](const std::string &k, const std::string &d)
  { return args.count(k) ? args[k] : d; };

  freezing_column::Case c;
  c.H                    = std::stod(get("H", "9"));
  c.h                    = std::stod(get("h", "0.2"));
  c.columns              = std::stoul(get("columns", "1"));
  c.points_per_direction = std::stoul(get("ppc", "2"));
  c.initial_temperature  = get("T0", "0");
  {
    // The reference needs the initial temperature as a number: refuse an expression.
    std::size_t used = 0;
    c.reference_T0   = std::stod(c.initial_temperature, &used);
    if (used != c.initial_temperature.size())
    {
      std::fprintf(stderr,
                   "freezing_verification: T0 must be a number, not '%s'\n",
                   c.initial_temperature.c_str());
      return 2;
    }
  }
  const double top           = std::stod(get("top", "-5"));
  const bool   sine          = get("sine", "0") == "1";
  c.top                      = sine ? get("top", "-5") + " * sin(2 * pi * t)" : get("top", "-5");
  c.top_value                = [=](double t) { return sine ? top * std::sin(2 * M_PI * t) : top; };
  const std::string transfer = get("transfer", "APIC");
  if (transfer == "APIC")
    c.transfer = frost::mpm::ThermalParameters::Transfer::apic;
  else if (transfer == "FLIP" || transfer == "PIC")
  {
    c.transfer      = frost::mpm::ThermalParameters::Transfer::flip;
    c.flip_fraction = transfer == "FLIP" ? 1.0 : 0.0;
  }
  else
  {
    std::fprintf(stderr, "freezing_verification: transfer=APIC, FLIP or PIC\n");
    return 2;
  }
  c.shape           = get("shape", "GIMP") == "GIMP" ? frost::mpm::ShapeFunctionType::gimp
                                                     : frost::mpm::ShapeFunctionType::standard;
  c.dt              = std::stod(get("dt", "1e-4"));
  c.form            = get("form", "enthalpy") == "enthalpy"
                          ? frost::mpm::ThermalParameters::LatentHeatForm::enthalpy
                          : frost::mpm::ThermalParameters::LatentHeatForm::apparent_capacity;
  c.P0              = std::stod(get("P0", "1e5"));
  c.lambda          = std::stod(get("lambda", "0.4"));
  c.latent_heat     = std::stod(get("latent", "334e3"));
  c.reference_cells = std::stoul(get("reference_cells", "450"));
  c.phase_change    = get("phase_change", "1") == "1";
  c.track_energy    = get("energy", "0") == "1";
  if (args.count("flip"))
    c.flip_fraction = std::stod(args["flip"]);
  if (args.count("levels") && std::stoul(args["levels"]) > 0)
  {
    using Indicator       = frost::mpm::AdaptiveRefinementParameters::Indicator;
    c.adaptive.indicators = {Indicator::ice_saturation_band, Indicator::temperature_gradient};
    c.adaptive.temperature_gradient = std::stod(get("gradient", "5"));
    c.adaptive.minimum_level        = 0;
    c.adaptive.maximum_level        = std::stoul(args["levels"]);
    c.adaptive.interval             = std::stoul(get("interval", "10"));
    // fixed=0: the top cells are not kept at the maximum level ('Refine at fixed
    // temperatures = false'): they are split during the run (doc/mpm.md).
    c.adaptive.refine_at_fixed_temperatures = get("fixed", "1") == "1";
    c.adaptive.merge_points                 = get("merge", "0") == "1";
    // region=EXPR: also refine where EXPR (of x, y) is nonzero; front=0: by the region alone, a
    // fixed grid whose levels meet where the front passes.
    if (args.count("region"))
    {
      c.adaptive.region = args["region"];
      c.adaptive.indicators.push_back(Indicator::region);
    }
    if (get("front", "1") == "0")
      c.adaptive.indicators = {Indicator::region};
    if (args.count("band"))
    {
      const auto comma               = args["band"].find(',');
      c.adaptive.ice_saturation_band = {
          {std::stod(args["band"].substr(0, comma)), std::stod(args["band"].substr(comma + 1))}};
    }
  }
  if ((args.count("region") || args.count("front")) && !c.adaptive.enabled())
  {
    std::fprintf(stderr, "freezing_verification: region= and front= need levels=N (N > 0)\n");
    return 2;
  }
  if (get("front", "1") == "0" && !args.count("region"))
  {
    std::fprintf(stderr, "freezing_verification: front=0 refines by region= alone: give one\n");
    return 2;
  }
  std::vector<double> times;
  {
    std::stringstream in(get("times", "0.05,0.1,0.2,0.5"));
    std::string       item;
    while (std::getline(in, item, ','))
      times.push_back(std::stod(item));
  }
  if (get("scene", "column") == "line_source")
  {
    if (c.track_energy)
    {
      std::fprintf(stderr, "freezing_verification: energy=1 is for the column, not scene=\n");
      return 2;
    }
    // The thermal part of Sec. 7 (freezing_column::run_line_source): h, dt, h_reference, times.
    const double h_ref = std::stod(get("h_reference", "0.1"));
    const double dt    = std::stod(get("dt", "2e-4"));
    std::printf("# line source (Sec. 7, heat alone): h = %g m, dt = %g s, reference at %g m\n",
                c.h,
                dt,
                h_ref);
    std::printf("# t (s)   max |T - T_ref| (C)   front at y = 6 m (m)   reference front (m)   "
                "cells   points   point-steps\n");
    std::vector<double> line_times;
    std::stringstream   in(get("times", "0.1,0.25,0.4,0.5,0.75,1"));
    std::string         item;
    while (std::getline(in, item, ','))
      line_times.push_back(std::stod(item));
    for (const auto &s : freezing_column::run_line_source(c.h, dt, h_ref, line_times, c.adaptive))
      std::printf("%8.4f %10.4f %10.4f %10.4f %8llu %8llu %12.0f\n",
                  s.time,
                  s.max_error,
                  s.front,
                  s.front_ref,
                  s.cells,
                  s.points,
                  s.point_steps);
    return 0;
  }
  std::printf(
      "# h = %g m, %u column(s), %u^2 points per cell, T0 = %s, top %s, %s, %s, %s, dt = %g s\n",
      c.h,
      c.columns,
      c.points_per_direction,
      c.initial_temperature.c_str(),
      c.top.c_str(),
      transfer.c_str(),
      get("shape", "GIMP").c_str(),
      get("form", "enthalpy").c_str(),
      c.dt);
  std::printf("# t (s)   max |T - T_ref| (C)   front (m)   reference front (m)\n");
  // profile=FILE: every point's height, temperature and liquid saturation and the reference's
  // temperature there, at every sample time.
  std::ofstream profile;
  if (args.count("profile"))
  {
    profile.open(args["profile"]);
    profile << "t,y,T,S_l,T_ref\n";
  }
  const auto observe = [&](const double                         t,
                           const frost::mpm::MaterialPoints<2> &points,
                           const frost_reference::Solver       &reference)
  {
    if (!profile.is_open())
      return;
    using Layout = frost::mpm::PropertyLayout<2>;
    for (const auto &p : points.particle_handler)
      if (p.get_location()[0] < c.h / 2) // the first column of points
        profile << t << ',' << p.get_location()[1] << ',' << p.get_properties()[Layout::temperature]
                << ',' << p.get_properties()[Layout::liquid_saturation] << ','
                << reference.temperature_at(p.get_location()[1]) << '\n';
  };
  // neumann=1: the Neumann similarity solution of the two-phase Stefan problem (top and T0 as
  // T_s and T_i; meaningful for a steep SFCC, e.g. P0=1e3 lambda=0.9, while the column is
  // deep enough to be a half-space) next to both.
  const bool                           neumann = get("neumann", "0") == "1";
  const frost_reference::NeumannStefan stefan(freezing_column::reference_material(c),
                                              top,
                                              c.reference_T0);
  std::vector<std::array<double, 2>>   neumann_errors;
  const auto                           observe_all = [&](const double                         t,
                               const frost::mpm::MaterialPoints<2> &points,
                               const frost_reference::Solver       &reference)
  {
    observe(t, points, reference);
    if (!neumann)
      return;
    using Layout   = frost::mpm::PropertyLayout<2>;
    double e_frost = 0, e_reference = 0;
    for (const auto &p : points.particle_handler)
    {
      const double z = c.H - p.get_location()[1], T_N = stefan.temperature(z, t);
      e_frost =
          freezing_column::worst(e_frost, std::abs(p.get_properties()[Layout::temperature] - T_N));
      e_reference =
          freezing_column::worst(e_reference,
                                 std::abs(reference.temperature_at(p.get_location()[1]) - T_N));
    }
    neumann_errors.push_back({{e_frost, e_reference}});
  };
  unsigned int k = 0;
  if (neumann)
    std::printf("# Neumann: Lambda = %.6f; columns %d-%d: its front (m), the largest |T - T_N| of "
                "Frost and of the reference at the points (C)\n",
                stefan.Lambda,
                c.track_energy ? 12 : 9,
                c.track_energy ? 14 : 11);
  if (c.adaptive.enabled())
    std::printf("# adaptive: up to %u levels below h, S_c band %g-%g and |grad T| > %g C/m, "
                "every %u steps\n",
                c.adaptive.maximum_level,
                c.adaptive.ice_saturation_band[0],
                c.adaptive.ice_saturation_band[1],
                c.adaptive.temperature_gradient,
                c.adaptive.interval);
  for (const auto &s : freezing_column::run(c, times, observe_all))
  {
    std::printf("%8.4f %10.4f %10.4f %10.4f", s.time, s.max_error, s.front, s.front_ref);
    std::printf(" %8llu %8llu %12.0f %8.2f", s.cells, s.points, s.point_steps, s.seconds);
    if (c.track_energy)
      std::printf(" %12.5e %12.5e %12.5e", s.energy_gain, s.energy_gain_ref, s.adaptation_gain);
    if (neumann)
      std::printf(" %10.4f %10.4f %10.4f",
                  stefan.front(s.time),
                  neumann_errors[k][0],
                  neumann_errors[k][1]);
    std::printf("\n");
    ++k;
  }
  return 0;
}
