#pragma once

// The state of a running scene, shared by the members of Scene in source/scene/. Only those
// files include this header.

#include <frost/io/checkpoint.h>
#include <frost/io/field_output.h>
#include <frost/io/probes.h>
#include <frost/mpm/adaptive_refinement.h>
#include <frost/mpm/background_grid.h>
#include <frost/mpm/heat_transfer.h>
#include <frost/mpm/hydro_mechanics.h>
#include <frost/mpm/material_points.h>
#include <frost/mpm/point_data.h>
#include <frost/mpm/shape_functions.h>
#include <frost/mpm/state_check.h>
#include <frost/scene/scene.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace frost
{
  /// The SIGINT or SIGTERM received while a scene's time loop runs (0: none; scene_time_loop.cc).
  int
  received_signal_number();


  template <int dim>
  struct Scene<dim>::State
  {
    State(MPI_Comm comm, const OutputParameters &output)
        : pcout(std::cout, dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        , is_root(dealii::Utilities::MPI::this_mpi_process(comm) == 0)
        , grid(comm)
        , points(grid)
        , probes(output.probes, "Output/Probes")
        , weights(grid)
        , probe_file(output.directory + "/probes.csv")
        , checkpoint_dir(output.directory + "/checkpoint")
    {
    }

    dealii::ConditionalOStream pcout;
    /// Where the models' preparation reports (rank 0's standard output, nothing elsewhere).
    std::ostream &
    log()
    {
      return is_root ? std::cout : silent;
    }
    std::ostream silent{nullptr};
    const bool   is_root;

    mpm::BackgroundGrid<dim> grid;
    mpm::MaterialPoints<dim> points;
    Probes<dim>              probes;

    /// A restart: the checkpoint read before anything was written, and its header.
    bool                    restart = false;
    checkpoint::Contents    restored;
    checkpoint::SceneHeader saved;
    /// Wall time of reading and checking the checkpoint's files (s).
    double read_seconds = 0;

    std::unique_ptr<mpm::HeatTransfer<dim>>   heat;
    std::unique_ptr<mpm::HydroMechanics<dim>> hydro_mechanics;
    /// The stress models (those of hydro_mechanics), nullptr without mechanics.
    physics::StressModels<dim> *models = nullptr;
    /// The model that keeps a record (rves.csv), if any.
    physics::EffectiveStressModel<dim> *recording_model = nullptr;

    /// Held by a pointer so that a run that stops can end it before the exception leaves run().
    std::unique_ptr<dealii::TimerOutput>  timer;
    std::chrono::steady_clock::time_point wall_start;
    std::unique_ptr<FieldOutput<dim>>     output;
    mpm::NodalVector                      nodal_mass, nodal_temperature;
    double                                heat_0 = 0, grain_mass_0 = 0;
    /// The extremes of the points' state over the steps of this run (the final report).
    mpm::StateExtremes extremes;

    mpm::ParticleGridWeights<dim>          weights;
    mpm::ShapeFunctionType                 shape = mpm::ShapeFunctionType::gimp;
    mpm::PointData<double>                 temperature_increment;
    mpm::PointData<dealii::Tensor<1, dim>> relative_velocity;
    /// Set when 'Grid/Adaptive refinement' names an indicator.
    std::unique_ptr<mpm::AdaptiveRefinement<dim>> adaptive;

    double              time          = 0;
    unsigned int        step          = 0;
    double              next_output   = 0;
    double              next_probe    = 0;
    unsigned int        next_snapshot = 0;
    std::vector<double> snapshots;

    const std::string probe_file, checkpoint_dir;
    /// The recording model's record (its record_file() in the output directory).
    std::string record_file;

    /// Re-checks what depends on the cell size after the mesh changed
    /// (BackgroundGrid::mesh_changed).
    mpm::MeshChangedSignal::Connection mesh_connection;

    /// Mass of the grains, n_s rho_s V summed over the points: constant by construction (Eq. 1).
    double
    grain_mass() const
    {
      using Layout = mpm::PropertyLayout<dim>;
      double local = 0;
      for (const auto &p : points.particle_handler)
      {
        const auto props = p.get_properties();
        local += (1 - props[Layout::porosity]) * props[Layout::volume];
      }
      return dealii::Utilities::MPI::sum(local, grid.comm);
    }
    mutable std::ofstream record_out;
  };
} // namespace frost
