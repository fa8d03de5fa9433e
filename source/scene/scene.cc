#include <frost/base/expression.h>
#include <frost/base/input_error.h>
#include <frost/io/progress.h>
#include <frost/io/vtu_output.h>
#include <frost/mpm/particle_to_grid.h>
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
    output_parameters.parse_parameters(prm);
    // Expressions are checked now, not when first evaluated, so that no output is written for a
    // file with a bad one.
    Expression<dim>(point_parameters.region, "Material points/Region");
    Expression<dim>(point_parameters.initial_temperature, "Material points/Initial temperature");
  }


  template <int dim>
  void
  Scene<dim>::run()
  {
    dealii::ConditionalOStream pcout(std::cout,
                                     dealii::Utilities::MPI::this_mpi_process(comm) == 0);

    // Everything that can refuse the scene comes before the output directory is made.
    mpm::BackgroundGrid<dim> grid(comm);
    mpm::MaterialPoints<dim> points(grid);
    grid.create(grid_parameters);
    points.generate(point_parameters, material);
    std::unique_ptr<mpm::HeatTransfer<dim>> heat;
    if (thermal.enabled)
    {
      heat                = std::make_unique<mpm::HeatTransfer<dim>>(grid, material, thermal);
      const double dt_max = heat->critical_time_step();
      char         line[300];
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
      dealii::TimerOutput::Scope t(timer, "output");
      output.write(grid, points, {{"mass", &nodal_mass}, {"T", &nodal_temperature}}, time);
    };
    auto transfer = [&]()
    {
      dealii::TimerOutput::Scope t(timer, "particle to grid");
      mpm::transfer_mass_and_temperature(grid, points, nodal_mass, nodal_temperature);
    };
    const double heat_0 = heat ? heat->heat_content(points) : 0.0;

    ProgressReporter progress(pcout, control.end_time);
    double           time = 0;
    unsigned int     step = 0;
    transfer();
    write_output(time);
    double next_output = output_parameters.interval;

    // Each part of the MPM step runs only if the scene switches it on.
    while (time < control.end_time * (1 - 1e-12))
    {
      const double dt = std::min(control.time_step, control.end_time - time);
      if (heat)
      {
        dealii::TimerOutput::Scope t(timer, "heat transfer");
        heat->step(points, time, dt);
      }
      time += dt;
      ++step;
      const bool last = !(time < control.end_time * (1 - 1e-12));
      const bool output_due =
          (output_parameters.interval > 0 && time >= next_output * (1 - 1e-12)) || last;
      if (output_parameters.progress)
        progress.update(step, time, dt, last);
      if (output_due)
      {
        transfer();
        write_output(time);
        while (next_output <= time * (1 + 1e-12) && output_parameters.interval > 0)
          next_output += output_parameters.interval;
      }
    }

    // Conservation of mass by the transfer: the nodal masses add up to the points' mass.
    using Layout = mpm::PropertyLayout<dim>;
    const double point_mass =
        points.global_sum(Layout::solid_mass) + points.global_sum(Layout::liquid_mass);
    const double grid_mass = nodal_mass.l1_norm();
    char         line[300];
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
  }

  template class Scene<2>;
} // namespace frost
