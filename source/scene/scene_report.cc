// What a scene reports: the models' failures as they happen, and the final report.
#include <frost/base/input_error.h>
#include <frost/scene/scene.h>
#include <frost/scene/scene_state.h>

#include <algorithm>
#include <cstdio>

namespace frost
{
  template <int dim>
  void
  Scene<dim>::report_failures()
  {
    // The failures of this step (the same list on every rank).
    auto &s = *state;
    if (!s.models)
      return;
    for (unsigned int m = 0; m < s.models->n_models(); ++m)
    {
      const auto &failures = (*s.models)[m].new_failures();
      for (const auto &f : failures)
      {
        // Where the point is now (its owner knows).
        double x[dim] = {};
        for (const auto &particle : s.points.particle_handler)
          if (particle.get_id() == f.id)
            for (unsigned int d = 0; d < dim; ++d)
              x[d] = particle.get_location()[d];
        for (double &v : x)
          v = dealii::Utilities::MPI::sum(v, comm);
        char        line[400];
        std::string where;
        for (unsigned int d = 0; d < dim; ++d)
        {
          std::snprintf(line, sizeof(line), "%s%.6g", d == 0 ? "" : ", ", x[d]);
          where += line;
        }
        std::snprintf(line,
                      sizeof(line),
                      "material point %llu at (%s), t = %.9g s (step %u)",
                      f.id,
                      where.c_str(),
                      s.time,
                      s.step);
        const std::string what  = "the " + f.subject + " of " + line + " failed: " + f.reason;
        const auto       &model = (*s.models)[m];
        if (model.continues_after_failure())
        {
          s.pcout << "Warning: " << what << "; the point keeps its last stress." << std::endl;
          continue;
        }
        const std::string directory = output_parameters.directory + "/failure-checkpoint";
        write_checkpoint(directory);
        stop_timing();
        throw RunStopped(what +
                             (failures.size() > 1
                                  ? " (" + std::to_string(failures.size() - 1) + " more " +
                                        f.subject + "s failed in the same step)"
                                  : std::string()) +
                             ". The state at the end of that step is in '" + directory + "'" +
                             model.failure_note(),
                         3);
      }
    }
  }


  template <int dim>
  void
  Scene<dim>::stop_timing()
  {
    auto &s = *state;
    if (s.models)
      for (unsigned int m = 0; m < s.models->n_models(); ++m)
        (*s.models)[m].stop_timing();
    s.timer.reset();
  }


  template <int dim>
  void
  Scene<dim>::final_report() const
  {
    using Layout  = mpm::PropertyLayout<dim>;
    const auto &s = *state;
    char        line[400];
    // Conservation of mass by the transfer: the nodal masses add up to the points' mass.
    const double point_mass =
        s.points.global_sum(Layout::solid_mass) + s.points.global_sum(Layout::liquid_mass);
    const double grid_mass = s.nodal_mass.l1_norm();
    std::snprintf(line,
                  sizeof(line),
                  "Finished: %u steps to t = %.6g s, %u outputs; mass on points %.9e kg, on grid "
                  "%.9e kg\n",
                  s.step,
                  s.time,
                  s.output->n_outputs(),
                  point_mass,
                  grid_mass);
    s.pcout << line;
    if (s.heat)
    {
      std::snprintf(line,
                    sizeof(line),
                    "Heat content of the points (without latent heat): %.9e J at t = 0, %.9e J "
                    "now\n",
                    s.heat_0,
                    s.heat->heat_content(s.points));
      s.pcout << line;
    }
    {
      // Of the fields the scene solves for (doc/extremes.md).
      const auto  e = s.extremes.reduced(comm);
      std::string parts;
      if (e.lowest_temperature <= e.highest_temperature)
      {
        if (hydraulics.enabled)
        {
          std::snprintf(line,
                        sizeof(line),
                        "|p| up to %.4e Pa (t = %.6g s)",
                        e.largest_pressure,
                        e.largest_pressure_time);
          parts += line;
        }
        if (s.heat)
        {
          std::snprintf(line,
                        sizeof(line),
                        "temperature %.4g to %.4g C",
                        e.lowest_temperature,
                        e.highest_temperature);
          parts += (parts.empty() ? "" : ", ") + std::string(line);
        }
        if (mechanics.enabled)
        {
          std::snprintf(line, sizeof(line), "displacement up to %.4e m", e.largest_displacement);
          parts += (parts.empty() ? "" : ", ") + std::string(line);
        }
      }
      if (!parts.empty())
        s.pcout << "Extremes over the steps of this run: " << parts << '\n';
    }
    if (s.hydro_mechanics)
    {
      std::snprintf(line,
                    sizeof(line),
                    "Grain mass: %.12e kg at the start, %.12e kg now\n",
                    s.grain_mass_0,
                    s.grain_mass());
      s.pcout << line;
    }
    if (s.models)
    {
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - s.wall_start).count();
      for (unsigned int m = 0; m < s.models->n_models(); ++m)
        s.pcout << (*s.models)[m].summary(wall);
    }
    if (hydraulics.enabled)
    {
      const auto &solver = s.hydro_mechanics->pressure_solver();
      std::snprintf(line,
                    sizeof(line),
                    "Pressure Poisson equation: %u solves, %.1f CG iterations per solve, %u AMG "
                    "set-ups\n",
                    solver.n_solves,
                    solver.n_solves ? double(solver.total_iterations) / solver.n_solves : 0.0,
                    solver.n_amg_setups);
      s.pcout << line;
    }
    if (s.adaptive)
    {
      const auto &a = *s.adaptive;
      std::snprintf(
          line,
          sizeof(line),
          "Adaptive refinement: %u adaptations; now %llu cells (at most %llu) to level "
          "%u, %llu points (at most %llu)\n",
          a.n_adaptations,
          static_cast<unsigned long long>(s.grid.triangulation.n_global_active_cells()),
          std::max(a.most_cells,
                   static_cast<unsigned long long>(s.grid.triangulation.n_global_active_cells())),
          s.grid.triangulation.n_global_levels() - 1,
          static_cast<unsigned long long>(s.points.n_global_points()),
          std::max(a.most_points, static_cast<unsigned long long>(s.points.n_global_points())));
      s.pcout << line;
      if (a.rve_merges > 0)
      {
        std::snprintf(line,
                      sizeof(line),
                      "Adaptive refinement: %llu groups of points with RVEs merged in this run, "
                      "each keeping the RVE nearest its mean stress (largest distance %.3g of "
                      "the mean)\n",
                      a.rve_merges,
                      a.largest_merge_jump);
        s.pcout << line;
      }
    }
  }


  template void
  Scene<2>::report_failures();
  template void
  Scene<2>::stop_timing();
  template void
  Scene<2>::final_report() const;
} // namespace frost
