// A soil column frozen or thawed from its top by Frost's heat step, next to the independent
// enthalpy reference of contrib/reference (converged finite volumes of Eq. 7 with Eq. 3). Shared
// by the phase-change tests and contrib/benchmarks/freezing_verification.
//
// The column is 0 <= y <= H, `columns` cells of size h wide, points_per_direction^2 points per
// cell, mechanics and hydraulics off, the top held at `top` (an expression of t), the bottom
// insulated; the conductivities are Table 2's scaled by `conductivity_scale` (one model second
// for a year, as in the paper's Sec. 6-7), the heat capacities physical.
#pragma once

#include <frost/mpm/adaptive_refinement.h>
#include <frost/mpm/heat_transfer.h>
#include <frost/mpm/shape_functions.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <freezing_reference.h>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace freezing_column
{
  using namespace frost;

  /// The larger of @p a and @p b, NaN if either is: a NaN error must fail a bound, and
  /// std::max(a, NaN) is a.
  inline double
  worst(const double a, const double b)
  {
    return std::isnan(a) || std::isnan(b) ? std::nan("") : std::max(a, b);
  }

  struct Case
  {
    double                           H = 9, h = 0.2;
    unsigned int                     columns = 1, points_per_direction = 2;
    std::string                      initial_temperature = "0";
    double                           reference_T0  = 0; ///< the same as a number, for the reference
    std::string                      top           = "-5";
    std::function<double(double)>    top_value     = [](double) { return -5.0; };
    mpm::ThermalParameters::Transfer transfer      = mpm::ThermalParameters::Transfer::apic;
    double                           flip_fraction = 1;
    mpm::ThermalParameters::LatentHeatForm form  = mpm::ThermalParameters::LatentHeatForm::enthalpy;
    mpm::ShapeFunctionType                 shape = mpm::ShapeFunctionType::gimp;
    double                                 dt    = 1e-4;
    double                                 porosity = 0.3;
    double                                 P0 = 1e5, lambda = 0.4, latent_heat = 334e3;
    double                                 conductivity_scale = 365 * 86400.0;
    bool                                   phase_change       = true;
    /// Record the energies of Sample (their evaluations at adaptations count in its seconds).
    bool track_energy = false;
    /// Reference resolution (cells over H).
    unsigned int reference_cells = 450;
    /// Adaptive refinement of Frost's grid (none unless an indicator is given); the levels
    /// count from the cells of size h.
    mpm::AdaptiveRefinementParameters adaptive;
  };

  inline physics::MaterialParameters
  frost_material(const Case &c)
  {
    physics::MaterialParameters m;
    m.porosity                   = c.porosity;
    m.phase_change               = c.phase_change;
    m.phases.c_s                 = 800;
    m.phases.c_l                 = 4200;
    m.phases.c_c                 = 2060;
    m.phases.kappa_s             = 2.4 * c.conductivity_scale;
    m.phases.kappa_l             = 0.6 * c.conductivity_scale;
    m.phases.kappa_c             = 2.2 * c.conductivity_scale;
    m.freezing_curve.P0          = c.P0;
    m.freezing_curve.lambda      = c.lambda;
    m.freezing_curve.latent_heat = c.latent_heat;
    m.freezing_curve.ice_density = m.phases.rho_c;
    return m;
  }

  inline frost_reference::Material
  reference_material(const Case &c)
  {
    frost_reference::Material m;
    m.porosity     = c.porosity;
    m.kappa_s      = 2.4 * c.conductivity_scale;
    m.kappa_l      = 0.6 * c.conductivity_scale;
    m.kappa_c      = 2.2 * c.conductivity_scale;
    m.P0           = c.P0;
    m.lambda       = c.lambda;
    m.latent_heat  = c.latent_heat;
    m.phase_change = c.phase_change;
    return m;
  }

  /// What one sample time gives.
  struct Sample
  {
    double time;
    double max_error;        ///< largest |T_p - T_ref(y_p)| over the points (C)
    double front, front_ref; ///< depth below the top where S_l = 1/2 (m), points and reference
    /// Cost so far: the cells and points now, and the sum over the steps of the points stepped.
    unsigned long long cells = 0, points = 0;
    double             point_steps = 0;
    double             seconds     = 0; ///< wall time of Frost's steps and adaptations
    /// Energy gained since t = 0 (J per unit area of the column's cross-section): the points'
    /// (sum V e(T_p; phi_p) over the column's width), the reference's, and the part of the
    /// points' that came with adaptations (their energy after an adaptation less before).
    double energy_gain = 0, energy_gain_ref = 0, adaptation_gain = 0;
  };

  /// Depth of the first S_l = 1/2 crossing from the top, linear between rows of points (the
  /// rows' mean S_l); NaN if there is none.
  inline double
  points_front(const mpm::MaterialPoints<2> &points, const double H)
  {
    using Layout = mpm::PropertyLayout<2>;
    std::map<long, std::pair<double, double>> rows; // key: y in 1e-9 m -> (sum S_l, count)
    std::map<long, double>                    row_y;
    for (const auto &p : points.particle_handler)
    {
      const long key = std::lround(p.get_location()[1] * 1e9);
      rows[key].first += p.get_properties()[Layout::liquid_saturation];
      rows[key].second += 1;
      row_y[key] = p.get_location()[1];
    }
    std::vector<std::pair<double, double>> profile; // (depth, S_l) from the top down
    for (auto it = rows.rbegin(); it != rows.rend(); ++it)
      profile.emplace_back(H - row_y[it->first], it->second.first / it->second.second);
    for (unsigned int k = 0; k + 1 < profile.size(); ++k)
    {
      const auto [z0, S0] = profile[k];
      const auto [z1, S1] = profile[k + 1];
      if ((S0 - 0.5) * (S1 - 0.5) <= 0 && S0 != S1)
        return z0 + (0.5 - S0) / (S1 - S0) * (z1 - z0);
    }
    return std::nan("");
  }

  /**
   * Runs @p c to each of @p times, comparing with the reference at the same times. The
   * reference runs alongside (its own steps, below Frost's). @p observe, if given, sees the
   * points and the reference at each sample time.
   */
  using Observer =
      std::function<void(double, const mpm::MaterialPoints<2> &, const frost_reference::Solver &)>;

  /**
   * The adaptive refinement of @p grid as the scene sets it up (none, a null pointer, unless
   * @p parameters has an indicator): the merged points' energies from @p material, with 'Refine
   * at fixed temperatures' the cells at @p fixed_temperature pinned, and the initial grid
   * adapted, @p generate making the points anew after each adaptation.
   */
  inline std::unique_ptr<mpm::AdaptiveRefinement<2>>
  adaptive_grid(mpm::BackgroundGrid<2>                  &grid,
                mpm::MaterialPoints<2>                  &points,
                const mpm::AdaptiveRefinementParameters &parameters,
                const unsigned int                       points_per_direction,
                const physics::MaterialParameters       &material,
                const std::string                       &fixed_temperature,
                const std::function<void()>             &generate)
  {
    if (!parameters.enabled())
      return nullptr;
    auto adaptive = std::make_unique<mpm::AdaptiveRefinement<2>>(grid,
                                                                 points,
                                                                 parameters,
                                                                 points_per_direction);
    adaptive->set_material(material);
    if (parameters.refine_at_fixed_temperatures)
      adaptive->pin_fixed_temperatures(fixed_temperature);
    adaptive->adapt_initial_grid(0, generate);
    return adaptive;
  }


  inline std::vector<Sample>
  run(const Case &c, const std::vector<double> &times, const Observer &observe = nullptr)
  {
    mpm::BackgroundGrid<2> grid(MPI_COMM_WORLD);
    mpm::GridParameters<2> g;
    g.lower = dealii::Point<2>(0, 0);
    g.upper = dealii::Point<2>(c.columns * c.h, c.H);
    g.cells = {{c.columns, static_cast<unsigned int>(std::lround(c.H / c.h))}};
    grid.create(g);
    const auto                   material = frost_material(c);
    mpm::MaterialPoints<2>       points(grid);
    mpm::MaterialPointParameters pp;
    pp.points_per_direction = c.points_per_direction;
    pp.initial_temperature  = c.initial_temperature;
    pp.gimp                 = c.shape == mpm::ShapeFunctionType::gimp;
    points.generate(pp, material);
    mpm::ThermalParameters thermal;
    thermal.enabled           = true;
    thermal.transfer          = c.transfer;
    thermal.flip_fraction     = c.flip_fraction;
    thermal.latent_heat_form  = c.form;
    thermal.fixed_temperature = "top: " + c.top;
    mpm::HeatTransfer<2>        heat(grid, material, thermal);
    mpm::ParticleGridWeights<2> weights(grid);
    const auto                  adaptive = adaptive_grid(grid,
                                        points,
                                        c.adaptive,
                                        c.points_per_direction,
                                        material,
                                        thermal.fixed_temperature,
                                        [&]() { points.generate(pp, material); });
    weights.compute(points, c.shape);

    frost_reference::Solver reference(reference_material(c),
                                      c.H,
                                      0,
                                      c.reference_cells,
                                      0,
                                      [&](double, double) { return c.reference_T0; });
    reference.add_fixed_temperature({{c.reference_cells}, c.top_value});

    using Layout = mpm::PropertyLayout<2>;
    std::vector<Sample> samples;
    double              t = 0, point_steps = 0, seconds = 0;
    unsigned int        n_steps         = 0;
    const double        width           = c.columns * c.h;
    const double        E0              = c.track_energy ? heat.energy(points) / width : 0;
    const double        E0_ref          = c.track_energy ? reference.total_energy() : 0;
    double              adaptation_gain = 0;
    for (const double t_sample : times)
    {
      while (t < t_sample * (1 - 1e-12))
      {
        const double step  = std::min(c.dt, t_sample - t);
        const auto   start = std::chrono::steady_clock::now();
        heat.step(points, weights, t, step);
        t += step;
        point_steps += points.n_global_points();
        if (adaptive && adaptive->due(++n_steps))
        {
          const double before = c.track_energy ? heat.energy(points) / width : 0;
          if (adaptive->adapt(t))
          {
            weights.compute(points, c.shape);
            if (c.track_energy)
              adaptation_gain += heat.energy(points) / width - before;
          }
        }
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
      reference.advance_to(t_sample);
      Sample s{t_sample, 0, points_front(points, c.H), c.H - reference.front(0.5)};
      s.cells           = grid.triangulation.n_global_active_cells();
      s.points          = points.n_global_points();
      s.point_steps     = point_steps;
      s.seconds         = seconds;
      s.energy_gain     = c.track_energy ? heat.energy(points) / width - E0 : 0;
      s.energy_gain_ref = c.track_energy ? reference.total_energy() - E0_ref : 0;
      s.adaptation_gain = adaptation_gain;
      for (const auto &p : points.particle_handler)
        s.max_error = worst(s.max_error,
                            std::abs(p.get_properties()[Layout::temperature] -
                                     reference.temperature_at(p.get_location()[1])));
      samples.push_back(s);
      if (observe)
        observe(t_sample, points, reference);
    }
    return samples;
  }
} // namespace freezing_column

namespace freezing_column
{
  /**
   * The thermal part of the paper's Sec. 7 scene (examples/freeze_thaw): 12 m x 9 m of soil at
   * 0 C, porosity 0.1633, Table 2's heat capacities as printed (grains 4200, water 800, ice 2060
   * J/kg/C) and conductivities times 365 x 86400, the line source x = 0, 3 <= y <= 9 m at
   * -5 sin(2 pi t); heat alone, the other boundaries insulated. Frost at @p h (2 x 2 points,
   * GIMP, APIC, dt) against the 2D reference at @p h_reference. A sample's front is the
   * distance from the source where S_l = 1/2 on the row of points nearest y = 6 m (on an
   * adaptive grid, @p adaptive_parameters: along the points of 5.9 m <= y < 6 m, wherever their
   * cells put them).
   */
  inline std::vector<Sample>
  run_line_source(const double                             h,
                  const double                             dt,
                  const double                             h_reference,
                  const std::vector<double>               &times,
                  const mpm::AdaptiveRefinementParameters &adaptive_parameters = {})
  {
    mpm::BackgroundGrid<2> grid(MPI_COMM_WORLD);
    mpm::GridParameters<2> g;
    g.lower = dealii::Point<2>(0, 0);
    g.upper = dealii::Point<2>(12, 9);
    g.cells = {{static_cast<unsigned int>(std::lround(12 / h)),
                static_cast<unsigned int>(std::lround(9 / h))}};
    grid.create(g);
    Case c;
    c.porosity      = 0.1633;
    auto material   = frost_material(c);
    material.phases = physics::PhaseProperties(); // Table 2 as printed
    material.phases.kappa_s *= c.conductivity_scale;
    material.phases.kappa_l *= c.conductivity_scale;
    material.phases.kappa_c *= c.conductivity_scale;
    mpm::MaterialPoints<2>       points(grid);
    mpm::MaterialPointParameters pp;
    points.generate(pp, material);
    mpm::ThermalParameters thermal;
    thermal.enabled           = true;
    thermal.fixed_temperature = "segment(0, 3, 0, 9): -5 * sin(2 * pi * t)";
    mpm::HeatTransfer<2>        heat(grid, material, thermal);
    mpm::ParticleGridWeights<2> weights(grid);
    const auto                  adaptive = adaptive_grid(grid,
                                        points,
                                        adaptive_parameters,
                                        pp.points_per_direction,
                                        material,
                                        thermal.fixed_temperature,
                                        [&]() { points.generate(pp, material); });
    weights.compute(points, mpm::ShapeFunctionType::gimp);

    auto rm = reference_material(c);
    rm.c_s  = 4200;
    rm.c_l  = 800;
    frost_reference::Solver reference(rm,
                                      12,
                                      9,
                                      static_cast<unsigned int>(std::lround(12 / h_reference)),
                                      static_cast<unsigned int>(std::lround(9 / h_reference)),
                                      [](double, double) { return 0.0; });
    reference.add_fixed_temperature({reference.nodes_on_line(0, 3, 9, false),
                                     [](double t) { return -5 * std::sin(2 * M_PI * t); }});

    using Layout              = mpm::PropertyLayout<2>;
    const double        row_y = std::floor(6 / (h / 2)) * (h / 2) - h / 4; // the row just below 6 m
    std::vector<Sample> samples;
    double              t = 0, point_steps = 0;
    unsigned int        n_steps = 0;
    for (const double t_sample : times)
    {
      while (t < t_sample * (1 - 1e-12))
      {
        const double step = std::min(dt, t_sample - t);
        heat.step(points, weights, t, step);
        t += step;
        point_steps += points.n_global_points();
        if (adaptive && adaptive->due(++n_steps) && adaptive->adapt(t))
          weights.compute(points, mpm::ShapeFunctionType::gimp);
      }
      reference.advance_to(t_sample);
      Sample s{t_sample, 0, std::nan(""), std::nan("")};
      s.cells       = grid.triangulation.n_global_active_cells();
      s.points      = points.n_global_points();
      s.point_steps = point_steps;
      std::vector<std::pair<double, double>> row; // (x, S_l)
      for (const auto &p : points.particle_handler)
      {
        const auto x = p.get_location();
        s.max_error  = worst(s.max_error,
                            std::abs(p.get_properties()[Layout::temperature] -
                                     reference.temperature_at(x[0], x[1])));
        if (adaptive ? x[1] >= 5.9 && x[1] < 6 : std::abs(x[1] - row_y) < 1e-9)
          row.emplace_back(x[0], p.get_properties()[Layout::liquid_saturation]);
      }
      std::sort(row.begin(), row.end());
      for (unsigned int k = 0; k + 1 < row.size(); ++k)
        if ((row[k].second - 0.5) * (row[k + 1].second - 0.5) <= 0 &&
            row[k].second != row[k + 1].second)
        {
          s.front = row[k].first + (0.5 - row[k].second) / (row[k + 1].second - row[k].second) *
                                       (row[k + 1].first - row[k].first);
          break;
        }
      for (double x = 0; x < 12; x += h_reference / 4)
      {
        const double S0 = reference.saturation_at(x, row_y),
                     S1 = reference.saturation_at(x + h_reference / 4, row_y);
        if ((S0 - 0.5) * (S1 - 0.5) <= 0 && S0 != S1)
        {
          s.front_ref = x + (0.5 - S0) / (S1 - S0) * h_reference / 4;
          break;
        }
      }
      samples.push_back(s);
    }
    return samples;
  }
} // namespace freezing_column
