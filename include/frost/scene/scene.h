#pragma once

#include <frost/io/checkpoint.h>
#include <frost/io/output_parameters.h>
#include <frost/mpm/grid_parameters.h>
#include <frost/mpm/heat_transfer.h>
#include <frost/mpm/hydraulic_parameters.h>
#include <frost/mpm/material_point_parameters.h>
#include <frost/mpm/mechanics_parameters.h>
#include <frost/mpm/simulation_control.h>
#include <frost/physics/dem_rve_parameters.h>
#include <frost/physics/effective_stress_model.h>
#include <frost/physics/material_parameters.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>

#include <memory>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  /**
   * A Frost scene: everything one parameter file describes, and the driver that runs it.
   *
   * Construction parses and validates every parameter (including every expression), so that a bad
   * file is refused before anything is written; run() then creates the output directory and
   * runs the scene.
   */
  template <int dim>
  class Scene
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    Scene(dealii::ParameterHandler &prm, MPI_Comm comm);

    void
    run();

  private:
    /// The effective-stress model of the material (Material/Effective stress model).
    std::unique_ptr<physics::EffectiveStressModel<dim>>
    make_stress_model(dealii::ConditionalOStream &pcout) const;

    MPI_Comm                      comm;
    mpm::SimulationControl        control;
    mpm::GridParameters<dim>      grid_parameters;
    mpm::MaterialPointParameters  point_parameters;
    physics::MaterialParameters   material;
    mpm::ThermalParameters        thermal;
    mpm::MechanicsParameters<dim> mechanics;
    mpm::HydraulicParameters<dim> hydraulics;
    physics::DemRveParameters     rve_parameters;
    OutputParameters              output_parameters;
    CheckpointParameters          checkpoint_parameters;
    /// "Section/Entry = value" lines of what a checkpoint must agree with (grid, points,
    /// material, DEM RVE, time step).
    std::string signature;
  };
} // namespace frost
