#include <frost/base/expression.h>
#include <frost/base/input_error.h>
#include <frost/coupling/rve_pool.h>
#include <frost/dem/packing.h>
#include <frost/io/particle_snapshot.h>
#include <frost/io/probes.h>
#include <frost/io/progress.h>
#include <frost/io/vtu_output.h>
#include <frost/mpm/hydro_mechanics.h>
#include <frost/mpm/particle_to_grid.h>
#include <frost/mpm/shape_functions.h>
#include <frost/scene/scene.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

namespace frost
{
  template <int dim>
  void
  Scene<dim>::declare_parameters(dealii::ParameterHandler &prm)
  {
    mpm::SimulationControl::declare_parameters(prm);
    mpm::GridParameters<dim>::declare_parameters(prm);
    mpm::MaterialPointParameters::declare_parameters(prm);
    physics::MaterialParameters::declare_parameters(prm);
    mpm::ThermalParameters::declare_parameters(prm);
    mpm::MechanicsParameters<dim>::declare_parameters(prm);
    mpm::HydraulicParameters<dim>::declare_parameters(prm);
    physics::DemRveParameters::declare_parameters(prm);
    OutputParameters::declare_parameters(prm);
  }


  template <int dim>
  Scene<dim>::Scene(dealii::ParameterHandler &prm, MPI_Comm comm)
      : comm(comm)
  {
    control.parse_parameters(prm);
    grid_parameters.parse_parameters(prm);
    point_parameters.parse_parameters(prm);
    material.parse_parameters(prm);
    thermal.parse_parameters(prm, dim);
    mechanics.parse_parameters(prm);
    hydraulics.parse_parameters(prm);
    rve_parameters.parse_parameters(prm);
    output_parameters.parse_parameters(prm);
    // Expressions are checked now, not when first evaluated, so that no output is written for a
    // file with a bad one.
    Expression<dim>(point_parameters.region, "Material points/Region");
    Expression<dim>(point_parameters.initial_temperature, "Material points/Initial temperature");
    Expression<dim>(point_parameters.initial_pore_pressure,
                    "Material points/Initial pore pressure");
    for (const auto &text : point_parameters.initial_stress)
      Expression<dim>(text, "Material points/Initial effective stress");
    Probes<dim>(output_parameters.probes, "Output/Probes");
  }


  namespace
  {
    /// Mass of the grains, n_s rho_s V summed over the points: constant by construction (Eq. 1).
    template <int dim>
    double
    grain_mass(const mpm::MaterialPoints<dim> &points, MPI_Comm comm)
    {
      using Layout = mpm::PropertyLayout<dim>;
      double local = 0;
      for (const auto &p : points.particle_handler)
      {
        const auto props = p.get_properties();
        local += (1 - props[Layout::porosity]) * props[Layout::volume];
      }
      return dealii::Utilities::MPI::sum(local, comm);
    }
  } // namespace


  template <int dim>
  std::unique_ptr<physics::EffectiveStressModel<dim>>
  Scene<dim>::make_stress_model(dealii::ConditionalOStream &pcout) const
  {
    if (material.stress_model == physics::MaterialParameters::StressModel::linear_thermo_elastic)
      return std::make_unique<physics::LinearThermoElastic<dim>>(material.lame_lambda,
                                                                 material.shear_modulus,
                                                                 material.phases.beta_s);
    AssertThrow(dim == 2, dealii::ExcNotImplemented());
    // One packing for all points: loaded, or prepared here (as the RVE laboratory does).
    dem::RveState packing;
    if (!rve_parameters.packing_file.empty())
    {
      packing = physics::load_packing(rve_parameters);
    }
    else
    {
      pcout << "Preparing the RVE packing (" << rve_parameters.packing.n_grains << " grains)"
            << std::endl;
      packing = dem::generate_random_packing(rve_parameters.packing, rve_parameters.contact);
      dem::compact_isotropically(packing, rve_parameters.packing, nullptr);
    }
    {
      // The run's contact law (the packing may have been compacted with another friction).
      dem::Rve rve(packing);
      rve.set_parameters(rve_parameters.contact);
      packing = rve.state();
    }
    pcout << "Warning: the DEM RVE effective-stress model is being built (issue 5); see "
             "doc/coupling.md."
          << std::endl;
    if constexpr (dim == 2)
    {
      auto pool = std::make_unique<coupling::RvePool>(packing,
                                                      rve_parameters.increment,
                                                      material.phases.beta_s,
                                                      material.rve_p_wave_modulus);
      char line[200];
      std::snprintf(
          line,
          sizeof(line),
          "RVE stiffness within one increment of %u DEM steps: %.4e Pa (given: %.4e Pa)\n",
          rve_parameters.increment.steps,
          pool->measured_increment_modulus(),
          material.rve_p_wave_modulus);
      pcout << line;
      return pool;
    }
    else
      return nullptr;
  }


  template <int dim>
  void
  Scene<dim>::run()
  {
    using Layout = mpm::PropertyLayout<dim>;
    dealii::ConditionalOStream pcout(std::cout,
                                     dealii::Utilities::MPI::this_mpi_process(comm) == 0);
    char                       line[400];

    // Everything that can refuse the scene comes before the output directory is made.
    mpm::BackgroundGrid<dim> grid(comm);
    mpm::MaterialPoints<dim> points(grid);
    grid.create(grid_parameters);
    points.generate(point_parameters, material);
    Probes<dim> probes(output_parameters.probes, "Output/Probes");

    std::unique_ptr<mpm::HeatTransfer<dim>> heat;
    if (thermal.enabled)
    {
      heat                = std::make_unique<mpm::HeatTransfer<dim>>(grid, material, thermal);
      const double dt_max = heat->critical_time_step();
      std::snprintf(line,
                    sizeof(line),
                    "Explicit heat conduction: critical time step %.4e s (time step %.4e s)\n",
                    dt_max,
                    control.time_step);
      pcout << line;
      if (control.time_step > dt_max && !thermal.allow_unstable_step)
        throw InputError(
            "Entry 'Simulation control/Time step' = " + std::to_string(control.time_step) +
            " s exceeds the critical time step of explicit heat conduction, " +
            std::to_string(dt_max) +
            " s (h_min^2 (C / kappa)_min / (2 dim)). Choose a smaller step, or set "
            "'Heat transfer/Allow unstable time step = true'.");
    }
    std::unique_ptr<mpm::HydroMechanics<dim>> hydro_mechanics;
    if (mechanics.enabled || hydraulics.enabled)
      hydro_mechanics = std::make_unique<mpm::HydroMechanics<dim>>(grid,
                                                                   material,
                                                                   mechanics,
                                                                   hydraulics,
                                                                   make_stress_model(pcout));
    if (hydro_mechanics)
      hydro_mechanics->initialize_stresses(points);
    if (mechanics.enabled)
    {
      const double dt_max = hydro_mechanics->critical_time_step();
      std::snprintf(line,
                    sizeof(line),
                    "Explicit stress (p-wave, Eq. 20): critical time step %.4e s (time step "
                    "%.4e s)\n",
                    dt_max,
                    control.time_step);
      pcout << line;
      if (control.time_step > dt_max && !mechanics.allow_unstable_step)
        throw InputError(
            "Entry 'Simulation control/Time step' = " + std::to_string(control.time_step) +
            " s exceeds the p-wave critical time step of the explicit stress update, " +
            std::to_string(dt_max) +
            " s (0.6 h_min sqrt(rho_sc / M): Eq. 20 with a Courant factor, least favourable of "
            "frozen "
            "and unfrozen). "

            "Choose a smaller step, or set 'Mechanics/Allow unstable time step = true'.");
    }
    if (mechanics.enabled && hydraulics.enabled)
    {
      // The PPE (Eqs. 32-37) has a zero normal gradient of the pressure increment wherever the
      // pressure is not prescribed, which is consistent only where the corrector does not change
      // the normal velocity: every face the material touches must be drained or have its normal
      // solid velocity prescribed (doc/mpm.md).
      std::vector<unsigned int> touched(2 * dim, 0);
      for (const auto &cell : grid.triangulation.active_cell_iterators())
        if (cell->is_locally_owned() && points.particle_handler.n_particles_in_cell(cell) > 0)
          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              touched[cell->face(f)->boundary_id()] = 1;
      for (unsigned int f = 0; f < 2 * dim; ++f)
      {
        touched[f]   = dealii::Utilities::MPI::max(touched[f], comm);
        bool drained = false, constrained = false;
        for (const auto &c : hydraulics.pore_pressure)
          drained |= !c.region.is_segment && c.region.boundary_id == f;
        for (const auto &c : mechanics.solid_velocity)
          constrained |= !c.region.is_segment && c.region.boundary_id == f && c.component == f / 2;
        const char *names[] = {"left", "right", "bottom", "top", "front", "back"};
        if (touched[f] && !drained && !constrained)
          throw InputError(
              std::string("Boundary '") + names[f] +
              "' carries material but is neither drained ('Hydraulics/Pore pressure') nor held "
              "in its normal direction ('Mechanics/Solid velocity', component " +
              "xyz"[f / 2] +
              "). The pressure Poisson equation of the semi-implicit scheme needs one of the two "
              "on every face the material touches; a sealed face that moves freely is not "
              "supported.");
      }
    }
    prepare_output_directory(output_parameters, comm);

    dealii::TimerOutput timer(comm,
                              pcout,
                              output_parameters.timer_summary ? dealii::TimerOutput::summary
                                                              : dealii::TimerOutput::never,
                              dealii::TimerOutput::wall_times);
    pcout << "Grid: " << grid.triangulation.n_global_active_cells() << " cells, "
          << grid.dof_handler.n_dofs() << " nodes; material points: " << points.n_global_points()
          << "; ranks: " << dealii::Utilities::MPI::n_mpi_processes(comm) << std::endl;

    VtuOutput<dim>   output(output_parameters.directory);
    mpm::NodalVector nodal_mass, nodal_temperature;
    auto             write_output = [&](const double time)
    {
      dealii::TimerOutput::Scope                                    t(timer, "output");
      std::vector<std::pair<std::string, const mpm::NodalVector *>> fields = {
          {"mass", &nodal_mass},
          {"T", &nodal_temperature}};
      if (hydraulics.enabled && hydro_mechanics->nodal_pressure().size() > 0)
        fields.emplace_back("p", &hydro_mechanics->nodal_pressure());
      output.write(grid, points, fields, time);
    };
    auto transfer = [&]()
    {
      dealii::TimerOutput::Scope t(timer, "output");
      mpm::transfer_mass_and_temperature(grid, points, nodal_mass, nodal_temperature);
    };
    const double heat_0       = heat ? heat->heat_content(points) : 0.0;
    const double grain_mass_0 = grain_mass(points, comm);

    // Probes and snapshots start at t = 0, after a preparation stage if there is one.
    const std::string probe_file    = output_parameters.directory + "/probes.csv";
    auto              start_records = [&](const double time)
    {
      if (!probes.empty())
      {
        probes.attach(points, probe_file, comm);
        probes.record(points, time, comm);
      }
    };

    mpm::ParticleGridWeights<dim> weights(grid);
    const auto                    shape =
        point_parameters.gimp ? mpm::ShapeFunctionType::gimp : mpm::ShapeFunctionType::standard;
    std::vector<double>                 temperature_increment;
    std::vector<dealii::Tensor<1, dim>> relative_velocity;

    ProgressReporter progress(pcout, control.end_time);
    double           time = control.start_time;
    unsigned int     step = 0;
    transfer();
    write_output(time);
    double next_output = time + output_parameters.interval;
    double next_probe  = 0;
    if (time >= 0)
    {
      start_records(time);
      next_probe = time + output_parameters.probe_interval;
    }
    std::vector<double> snapshots;
    for (const double t : output_parameters.snapshot_times)
      if (t >= time)
        snapshots.push_back(t);
    unsigned int next_snapshot = 0;
    auto         snapshot_due  = [&](const double t)
    { return next_snapshot < snapshots.size() && t == snapshots[next_snapshot]; };
    if (snapshot_due(time))
    {
      write_particle_snapshot(points, output_parameters.directory, time, comm);
      ++next_snapshot;
    }
    const double end = control.end_time;

    // Each part of the MPM step runs only if the scene switches it on.
    while (time < end - 1e-6 * control.time_step)
    {
      // The step is shortened to land on t = 0 (end of a preparation stage) and on snapshots.
      double dt = std::min(control.time_step, end - time);
      if (time < 0)
        dt = std::min(dt, -time);
      if (next_snapshot < snapshots.size())
        dt = std::min(dt, snapshots[next_snapshot] - time);
      {
        dealii::TimerOutput::Scope t(timer, "transfers");
        weights.compute(points, shape);
      }
      temperature_increment.clear();
      if (heat)
      {
        dealii::TimerOutput::Scope t(timer, "temperature");
        relative_velocity.clear();
        for (const auto &p : points.particle_handler)
        {
          const auto props = p.get_properties();
          if (hydro_mechanics)
            temperature_increment.push_back(props[Layout::temperature]);
          if (hydraulics.enabled)
          {
            dealii::Tensor<1, dim> w;
            for (unsigned int d = 0; d < dim; ++d)
              w[d] = props[Layout::liquid_velocity + d] - props[Layout::solid_velocity + d];
            relative_velocity.push_back(w);
          }
        }
        heat->step(points, weights, time, dt, hydraulics.enabled ? &relative_velocity : nullptr);
        unsigned int k = 0;
        if (hydro_mechanics)
          for (const auto &p : points.particle_handler)
          {
            temperature_increment[k] =
                p.get_properties()[Layout::temperature] - temperature_increment[k];
            ++k;
          }
      }
      if (hydro_mechanics)
      {
        hydro_mechanics->step(points, weights, time, dt, temperature_increment, timer);
        if (mechanics.enabled)
        {
          dealii::TimerOutput::Scope t(timer, "transfers");
          points.particle_handler.sort_particles_into_subdomains_and_cells();
        }
      }
      const double previous = time;
      time += dt;
      // Round-off of many steps must not leave a sliver of a step before t = 0, a snapshot or
      // the end.
      if (std::abs(time) <= 1e-6 * control.time_step)
        time = 0;
      if (next_snapshot < snapshots.size() &&
          std::abs(time - snapshots[next_snapshot]) <= 1e-6 * control.time_step)
        time = snapshots[next_snapshot];
      if (std::abs(time - end) <= 1e-6 * control.time_step)
        time = end;
      ++step;
      if (previous < 0 && time >= 0)
      {
        // End of the preparation stage: displacements and strains count from here.
        for (auto &p : points.particle_handler)
        {
          auto props = p.get_properties();
          for (unsigned int d = 0; d < dim; ++d)
            props[Layout::displacement + d] = 0;
          for (unsigned int c = 0; c < Layout::n_sym; ++c)
            props[Layout::strain + c] = 0;
        }
        start_records(time);
        next_probe = time + output_parameters.probe_interval;
      }
      else if (time >= 0 && !probes.empty() && time >= next_probe - 1e-9 * control.time_step)
      {
        dealii::TimerOutput::Scope t(timer, "output");
        probes.record(points, time, comm);
        next_probe += output_parameters.probe_interval;
        if (next_probe < time)
          next_probe = time;
      }
      if (snapshot_due(time))
      {
        dealii::TimerOutput::Scope t(timer, "output");
        write_particle_snapshot(points, output_parameters.directory, time, comm);
        ++next_snapshot;
      }
      const bool last = !(time < end - 1e-6 * control.time_step);
      const bool output_due =
          (output_parameters.interval > 0 && time >= next_output - 1e-9 * control.time_step) ||
          last;
      if (output_parameters.progress)
        progress.update(step, time, dt, last);
      if (output_due)
      {
        transfer();
        write_output(time);
        while (next_output <= time + 1e-9 * control.time_step && output_parameters.interval > 0)
          next_output += output_parameters.interval;
      }
    }

    // Conservation of mass by the transfer: the nodal masses add up to the points' mass.
    const double point_mass =
        points.global_sum(Layout::solid_mass) + points.global_sum(Layout::liquid_mass);
    const double grid_mass = nodal_mass.l1_norm();
    std::snprintf(line,
                  sizeof(line),
                  "Finished: %u steps to t = %.6g s, %u outputs; mass on points %.9e kg, on grid "
                  "%.9e kg\n",
                  step,
                  time,
                  output.n_outputs(),
                  point_mass,
                  grid_mass);
    pcout << line;
    if (heat)
    {
      std::snprintf(line,
                    sizeof(line),
                    "Heat content of the points (without latent heat): %.9e J at t = 0, %.9e J "
                    "now\n",
                    heat_0,
                    heat->heat_content(points));
      pcout << line;
    }
    if (hydro_mechanics)
    {
      std::snprintf(line,
                    sizeof(line),
                    "Grain mass: %.12e kg at the start, %.12e kg now\n",
                    grain_mass_0,
                    grain_mass(points, comm));
      pcout << line;
    }
    if (hydro_mechanics && mechanics.enabled)
      if (const auto *pool = dynamic_cast<const coupling::RvePool *>(&hydro_mechanics->model()))
      {
        const double seconds =
            timer.get_summary_data(dealii::TimerOutput::total_wall_time)["stress update"];
        std::snprintf(line,
                      sizeof(line),
                      "RVEs: %zu on rank 0, %llu DEM steps, %.3e grain steps per second of the "
                      "stress update\n",
                      pool->size(),
                      static_cast<unsigned long long>(pool->dem_steps()),
                      seconds > 0 ? pool->grain_steps() / seconds : 0.0);
        pcout << line;
      }
    if (hydraulics.enabled)
    {
      const auto &solver = hydro_mechanics->pressure_solver();
      std::snprintf(line,
                    sizeof(line),
                    "Pressure Poisson equation: %u solves, %.1f CG iterations per solve, %u AMG "
                    "set-ups\n",
                    solver.n_solves,
                    solver.n_solves ? double(solver.total_iterations) / solver.n_solves : 0.0,
                    solver.n_amg_setups);
      pcout << line;
    }
  }

  template class Scene<2>;
} // namespace frost
