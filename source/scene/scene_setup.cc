// Scene set-up: the grid, the points, the physics the scene switches on, and every check that
// can refuse the scene, all before the output directory is made.
#include <frost/base/input_error.h>
#include <frost/mpm/boundary_conditions.h>
#include <frost/mpm/particle_to_grid.h>
#include <frost/mpm/state_check.h>
#include <frost/physics/stress_model_registry.h>
#include <frost/scene/scene.h>
#include <frost/scene/scene_state.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace frost
{
  namespace
  {
    /// A time in a message, with the digits that tell a step just above a limit from the limit.
    std::string
    seconds(const double t)
    {
      char text[40];
      std::snprintf(text, sizeof(text), "%.6g", t);
      return text;
    }
  } // namespace


  template <int dim>
  void
  Scene<dim>::set_up()
  {
    auto &s = *state;
    // A restart reads and checks its checkpoint before anything is written or prepared; an
    // adaptive scene's grid is then the checkpoint's forest.
    s.restart = !checkpoint_parameters.restart_from.empty();
    if (s.restart)
      read_restart();
    std::string forest;
    if (s.restart)
    {
      const auto &files      = s.restored.files;
      const bool  has_forest = std::find(files.begin(), files.end(), "forest") != files.end();
      if (grid_parameters.adaptive.enabled() && !has_forest)
        throw InputError("Checkpoint/Restart from = '" + checkpoint_parameters.restart_from +
                         "' holds no adapted forest (file 'forest' in files.bin), which this "
                         "scene with 'Grid/Adaptive refinement' needs.");
      // An HDF5 checkpoint carries the grid of every scene (the triangulation's own save).
      if (has_forest)
        forest = s.restored.directory + "/forest";
    }
    s.grid.create(grid_parameters, forest);
    s.points.generate(point_parameters, material);
    if (!s.restart && s.points.n_global_points() == 0)
      throw InputError(
          "'Material points/Region' = '" + point_parameters.region +
          "' holds none of the grid's point positions: the scene has no material points. "
          "Allowed: an expression of x, y that is positive somewhere in the grid.");
    if (grid_parameters.adaptive.enabled())
      set_up_adaptive_refinement();
    {
      const std::string what = mpm::find_non_finite<dim>(s.points, {}, nullptr, comm);
      if (!what.empty())
        throw InputError("The initial state is not finite: " + what +
                         ". Check the expressions of subsection 'Material points' (e.g. "
                         "'Initial temperature') for division by zero or the root or logarithm "
                         "of a negative number.");
    }

    if (thermal.enabled)
    {
      s.heat = std::make_unique<mpm::HeatTransfer<dim>>(s.grid, material, thermal);
      check_heat_time_step();
    }
    if (mechanics.enabled || hydraulics.enabled)
    {
      const physics::StressModelContext context{material, rve_parameters, comm, s.log()};
      s.hydro_mechanics = std::make_unique<mpm::HydroMechanics<dim>>(
          s.grid,
          material,
          mechanics,
          hydraulics,
          std::make_unique<physics::StressModels<dim>>(context));
    }
    if (s.hydro_mechanics && !s.restart)
      s.hydro_mechanics->initialize_stresses(s.points);
    if (mechanics.enabled)
      check_stress_time_step();
    if (mechanics.enabled && hydraulics.enabled)
      check_pressure_equation_boundaries();
    if (mechanics.enabled)
    {
      s.models = &s.hydro_mechanics->stress_models();
      for (unsigned int k = 0; k < s.models->n_models(); ++k)
        if (!(*s.models)[k].record_file().empty())
        {
          // The checkpoint keeps one record besides the probes'.
          if (s.recording_model != nullptr)
            throw InputError("Entry 'Material/Effective stress model': the models '" +
                             s.recording_model->name() + "' and '" + (*s.models)[k].name() +
                             "' both keep a record; one scene can hold one such model.");
          s.recording_model = &(*s.models)[k];
          s.record_file     = output_parameters.directory + "/" + s.recording_model->record_file();
        }
    }

    // A mesh change (refinement, repartitioning) changes the smallest cell and the faces the
    // material touches: the same checks again (the physics' own caches are connected already).
    s.mesh_connection = s.grid.mesh_changed.connect(
        [this]()
        {
          // Printed once at the start; checked again quietly.
          if (state->heat)
            check_heat_time_step(false);
          if (mechanics.enabled)
            check_stress_time_step(false);
          if (mechanics.enabled && hydraulics.enabled)
            check_pressure_equation_boundaries(false);
        });

    if (!s.restart)
      prepare_output_directory(output_parameters, comm);
    else if (s.is_root)
      std::filesystem::create_directories(output_parameters.directory);
    MPI_Barrier(comm);

    s.timer = std::make_unique<dealii::TimerOutput>(
        comm,
        s.pcout,
        output_parameters.timer_summary ? dealii::TimerOutput::summary : dealii::TimerOutput::never,
        dealii::TimerOutput::wall_times);
    s.wall_start   = std::chrono::steady_clock::now();
    s.output       = make_field_output<dim>(output_parameters);
    s.heat_0       = s.heat ? s.heat->heat_content(s.points) : 0.0;
    s.grain_mass_0 = s.grain_mass();
    s.shape =
        point_parameters.gimp ? mpm::ShapeFunctionType::gimp : mpm::ShapeFunctionType::standard;
    s.time = control.start_time;
    for (const double t : output_parameters.snapshot_times)
      if (t >= control.start_time)
        s.snapshots.push_back(t);
  }


  template <int dim>
  void
  Scene<dim>::set_up_adaptive_refinement()
  {
    using Indicator = mpm::AdaptiveRefinementParameters::Indicator;
    auto       &s   = *state;
    const auto &P   = grid_parameters.adaptive;
    const auto  k   = point_parameters.points_per_direction;
    if (k < 2 &&
        (P.uses(Indicator::temperature_gradient) || P.uses(Indicator::ice_saturation_gradient) ||
         P.uses(Indicator::pore_pressure_gradient)))
      throw InputError("'Grid/Adaptive refinement/Indicators': the gradient indicators compare "
                       "the points of a cell and need 'Material points/Points per cell "
                       "direction' of 2 or more (have " +
                       std::to_string(k) + ").");
    if (P.uses(Indicator::pore_pressure_gradient) && !hydraulics.enabled)
      throw InputError("'Grid/Adaptive refinement/Indicators': the pore pressure gradient "
                       "indicator needs the pore pressure, 'Hydraulics/Enabled = true'.");
    if (!P.split_points)
    {
      // Without splitting, a cell refined n levels below the initial grid holds k / 2^n points
      // per direction.
      const unsigned int n = P.maximum_level - grid_parameters.global_refinements;
      if (n >= 31 || (1u << n) > k)
        throw InputError("'Grid/Adaptive refinement/Maximum level' = " +
                         std::to_string(P.maximum_level) + " is " + std::to_string(n) +
                         " levels below the initial grid ('Grid/Global refinements' = " +
                         std::to_string(grid_parameters.global_refinements) +
                         "): with 'Split points = false' its cells would hold fewer than one "
                         "point each (" +
                         std::to_string(k) +
                         " per direction at the initial level). Allowed: at "
                         "most log2 of 'Points per cell direction' levels, or split points.");
    }
    s.adaptive = std::make_unique<mpm::AdaptiveRefinement<dim>>(s.grid, s.points, P, k);
    s.adaptive->set_material(material);
    if (thermal.enabled && P.refine_at_fixed_temperatures && !thermal.fixed_temperature.empty())
      s.adaptive->pin_fixed_temperatures(thermal.fixed_temperature);
    // The initial grid: adapted to the generated points, which are then generated anew on it.
    // A restart's grid is the checkpoint's (its points come with it in restore()).
    if (!s.restart)
      s.adaptive->adapt_initial_grid(control.start_time,
                                     [&]() { s.points.generate(point_parameters, material); });
  }


  template <int dim>
  unsigned int
  Scene<dim>::finer_levels() const
  {
    const auto &P = grid_parameters.adaptive;
    if (!P.enabled())
      return 0;
    const unsigned int finest = state->grid.triangulation.n_global_levels() - 1;
    return P.maximum_level > finest ? P.maximum_level - finest : 0;
  }


  template <int dim>
  void
  Scene<dim>::check_heat_time_step(const bool report) const
  {
    auto &s = *state;
    char  line[400];
    {
      // An adaptive grid may refine to its maximum level: its cells set the limit (h^2).
      const double finer  = std::pow(0.25, finer_levels());
      const double dt_max = s.heat->critical_time_step() * finer;
      std::snprintf(line,
                    sizeof(line),
                    "Explicit heat conduction: critical time step %.4e s (time step %.4e s)%s\n",
                    dt_max,
                    control.time_step,
                    finer < 1 ? " at the grid's maximum level" : "");
      if (report)
        s.pcout << line;
      if (control.time_step > dt_max && !thermal.allow_unstable_step)
        throw InputError("Entry 'Simulation control/Time step' = " + seconds(control.time_step) +
                         " s exceeds the critical time step of explicit heat conduction, " +
                         seconds(dt_max) +
                         " s (h_min^2 (C / kappa)_min / (2 dim)). Choose a smaller step, or set "
                         "'Heat transfer/Allow unstable time step = true'.");
    }
  }


  template <int dim>
  void
  Scene<dim>::check_stress_time_step(const bool report) const
  {
    auto &s = *state;
    char  line[400];
    {
      const double finer  = std::pow(0.5, finer_levels()); // h
      const double dt_max = s.hydro_mechanics->critical_time_step() * finer;
      std::snprintf(line,
                    sizeof(line),
                    "Explicit stress (p-wave, Eq. 20): critical time step %.4e s (time step "
                    "%.4e s)%s\n",
                    dt_max,
                    control.time_step,
                    finer < 1 ? " at the grid's maximum level" : "");
      if (report)
        s.pcout << line;
      if (control.time_step > dt_max && !mechanics.allow_unstable_step)
        throw InputError(
            "Entry 'Simulation control/Time step' = " + seconds(control.time_step) +
            " s exceeds the p-wave critical time step of the explicit stress update, " +
            seconds(dt_max) +
            " s (0.6 h_min sqrt(rho_sc / M): Eq. 20 with a Courant factor, least favourable of "
            "frozen and unfrozen). Choose a smaller step, or set 'Mechanics/Allow unstable time "
            "step = true'.");
    }
  }


  template <int dim>
  void
  Scene<dim>::check_pressure_equation_boundaries(const bool initial) const
  {
    using Layout = mpm::PropertyLayout<dim>;
    auto &s      = *state;
    // The PPE (Eqs. 32-37) has a zero normal gradient of the pressure increment wherever the
    // pressure is not prescribed, which is consistent only where the corrector does not change
    // the normal velocity: every face the material touches must be drained or have its normal
    // solid velocity prescribed (doc/mpm.md).
    // The same holds for a free surface inside the grid (room for heave): it faces grid face f
    // where a point's domain face carries the surface flag f but does not lie on that face.
    // Checked on the initial configuration only: after a mesh change during the run (adaptive
    // refinement) a surface that settled or heaved off its grid face is not a new free surface.
    std::vector<unsigned int> touched(2 * dim, 0), free_surface(2 * dim, 0);
    for (const auto &cell : s.grid.triangulation.active_cell_iterators())
      if (cell->is_locally_owned() && s.points.particle_handler.n_particles_in_cell(cell) > 0)
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            touched[cell->face(f)->boundary_id()] = 1;
    for (const auto &particle : s.points.particle_handler)
    {
      const auto         props = particle.get_properties();
      const unsigned int faces = static_cast<unsigned int>(props[Layout::boundary_faces]);
      const auto         x     = particle.get_location();
      for (unsigned int f = 0; f < 2 * dim; ++f)
        if ((faces >> f) & 1)
        {
          const unsigned int d = f / 2;
          const double       l = props[Layout::domain_half_length + d];
          const double edge = f % 2 == 0 ? x[d] - l - s.grid.lower[d] : s.grid.upper[d] - x[d] - l;
          if (initial && edge > 1e-9 * l)
            free_surface[f] = 1;
        }
    }
    bool node_set_drainage = false;
    for (const auto &c : hydraulics.pore_pressure)
      node_set_drainage |= !c.region.on_face();
    const char *names[] = {"left", "right", "bottom", "top", "front", "back"};
    for (unsigned int f = 0; f < 2 * dim; ++f)
    {
      touched[f]      = dealii::Utilities::MPI::max(touched[f], comm);
      free_surface[f] = dealii::Utilities::MPI::max(free_surface[f], comm);
      bool drained = false, constrained = false;
      for (const auto &c : hydraulics.pore_pressure)
        drained |= c.region.on_face() && c.region.boundary_id == f;
      for (const auto &c : mechanics.solid_velocity)
        constrained |= c.region.on_face() && c.region.boundary_id == f && c.component == f / 2;
      if (touched[f] && !drained && !constrained)
        throw InputError(
            std::string("Boundary '") + names[f] +
            "' carries material but is neither drained ('Hydraulics/Pore pressure') nor held "
            "in its normal direction ('Mechanics/Solid velocity', component " +
            "xyz"[f / 2] +
            "). The pressure Poisson equation of the semi-implicit scheme needs one of the two "
            "on every face the material touches; a sealed face that moves freely is not "
            "supported.");
      if (free_surface[f] && !node_set_drainage && !constrained)
        throw InputError(
            std::string("The material has a free surface facing the grid's '") + names[f] +
            "' face (room beyond 'Material points/Region'), and it is not drained: a sealed "
            "surface that moves freely is not supported. Drain it through the nodes at and "
            "beyond it, e.g. 'Hydraulics/Pore pressure = where(y > 9 - 1e-9): 0' for a "
            "surface at y = 9.");
    }
  }


  template void
  Scene<2>::set_up();
  template void
  Scene<2>::set_up_adaptive_refinement();
  template unsigned int
  Scene<2>::finer_levels() const;
  template void
  Scene<2>::check_heat_time_step(bool) const;
  template void
  Scene<2>::check_stress_time_step(bool) const;
  template void
  Scene<2>::check_pressure_equation_boundaries(bool) const;
} // namespace frost
