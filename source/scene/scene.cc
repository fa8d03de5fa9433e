#include <frost/base/expression.h>
#include <frost/scene/scene.h>
#include <frost/scene/scene_state.h>

#include <deal.II/base/parameter_handler.h>

#include <sstream>
#include <utility>

namespace frost
{
  namespace
  {
    /// The entries a checkpoint must agree with, one "Section/Entry = value" per line.
    std::string
    scene_signature(dealii::ParameterHandler &prm)
    {
      std::ostringstream all;
      prm.print_parameters(all, dealii::ParameterHandler::ShortPRM);
      std::istringstream       in(all.str());
      std::vector<std::string> path;
      std::string              line, out;
      auto                     trim = [](std::string s)
      {
        const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
        return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
      };
      while (std::getline(in, line))
      {
        line = trim(line);
        if (line.rfind("subsection ", 0) == 0)
          path.push_back(trim(line.substr(11)));
        else if (line == "end")
          path.pop_back();
        else if (line.rfind("set ", 0) == 0 && !path.empty())
        {
          const auto  eq    = line.find('=');
          std::string entry = path[0];
          for (std::size_t k = 1; k < path.size(); ++k)
            entry += "/" + path[k];
          entry += "/" + trim(line.substr(4, eq - 4));
          const bool relevant =
              (path[0] == "Grid" || path[0] == "Material points" || path[0] == "Material" ||
               (path[0] == "DEM RVE" && (path.size() < 2 || path[1] != "Failure")) ||
               entry == "Simulation control/Time step" || entry == "Simulation control/Start time");
          // An entry added after the checkpoint format, at its default, changes nothing: leaving
          // it out keeps older checkpoints valid.
          const std::string                                  value   = trim(line.substr(eq + 1));
          static const std::pair<const char *, const char *> added[] = {
              {"Material points/Material id", "0"},
              {"DEM RVE/Where needed/Softening shear strain", "0"},
              {"Grid/Adaptive refinement/Level function", "0"}};
          bool added_at_default = false;
          for (const auto &[name, default_value] : added)
            added_at_default = added_at_default || (entry == name && value == default_value);
          if (relevant && !added_at_default)
            out += entry + " = " + value + "\n";
        }
      }
      return out;
    }
  } // namespace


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
    CheckpointParameters::declare_parameters(prm);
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
    // The entry is the RVE laboratory's; an MPM scene would ignore it without a word.
    if (!rve_parameters.save_packing_file.empty())
      throw InputError("Entry 'DEM RVE/Packing/Save packing to' = '" +
                       rve_parameters.save_packing_file +
                       "' has no effect in an MPM scene: the RVE laboratory ('Scene = rve "
                       "laboratory') saves the packings it prepares. Prepare and save one there, "
                       "and load it here with 'DEM RVE/Packing/Packing file' (the scene then "
                       "equilibrates it as it does its own).");
    output_parameters.parse_parameters(prm);
    checkpoint_parameters.parse_parameters(prm);
    signature = scene_signature(prm);
    if (output_parameters.records == RecordFormat::hdf5)
    {
      std::ostringstream text;
      prm.print_parameters(text, dealii::ParameterHandler::ShortPRM);
      parameter_text = text.str();
    }
    // Expressions are checked now, not when first evaluated, so that no output is written for a
    // file with a bad one.
    Expression<dim>(point_parameters.region, "Material points/Region");
    Expression<dim>(point_parameters.material_id, "Material points/Material id");
    Expression<dim>(point_parameters.initial_temperature, "Material points/Initial temperature");
    Expression<dim>(point_parameters.initial_pore_pressure,
                    "Material points/Initial pore pressure");
    for (const auto &text : point_parameters.initial_stress)
      Expression<dim>(text, "Material points/Initial effective stress");
    Probes<dim>(output_parameters.probes, "Output/Probes");
  }


  template <int dim>
  Scene<dim>::~Scene() = default;


  template <int dim>
  void
  Scene<dim>::run()
  {
    state = std::make_unique<State>(comm, output_parameters);
    try
    {
      set_up();
      if (state->restart)
        restore();
      auto &s = *state;
      s.pcout << "Grid: " << s.grid.triangulation.n_global_active_cells() << " cells, "
              << s.grid.dof_handler.n_dofs()
              << " nodes; material points: " << s.points.n_global_points()
              << "; ranks: " << dealii::Utilities::MPI::n_mpi_processes(comm) << std::endl;
      if (!s.restart)
        start_output();
      time_loop();
      final_report();
      stop_timing();
    }
    catch (...)
    {
      // The timers end here, quietly: left to the unwinding, deal.II's TimerOutput prints a
      // banner about skipped MPI communication over the run's one message.
      if (state->timer)
        state->timer->disable_output();
      stop_timing();
      throw;
    }
  }

  template class Scene<2>;
} // namespace frost
