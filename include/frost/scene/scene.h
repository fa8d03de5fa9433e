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
#include <frost/physics/material_parameters.h>

#include <deal.II/base/mpi.h>

#include <memory>
#include <string>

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
   * file is refused before anything is written. run() then goes through the scene's life, one
   * member each, in the file named after it (source/scene/):
   * - set_up() (scene_setup.cc): grid, points, the physics the scene switches on and the checks
   *   that can refuse it, then the output directory;
   * - read_restart() and restore() (scene_restart.cc): a checkpoint is read and checked before
   *   anything is written, and its state restored once the scene is built;
   * - time_loop() (scene_time_loop.cc): the steps, with outputs, records and snapshots;
   * - write_checkpoint() (scene_checkpoint.cc), on schedule, on a signal or a failure;
   * - report_failures() and final_report() (scene_report.cc).
   * The state these share lives in Scene::State (scene/scene_state.h).
   */
  template <int dim>
  class Scene
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    Scene(dealii::ParameterHandler &prm, MPI_Comm comm);

    ~Scene();

    void
    run();

    /// The state of a running scene (scene/scene_state.h).
    struct State;

  private:
    /// Builds grid, points and physics, checks what can refuse the scene (time steps, the
    /// boundaries of the pressure equation), then prepares the output directory.
    void
    set_up();

    /// Checks 'Grid/Adaptive refinement' against the rest of the scene, then adapts the
    /// initial grid ('Initial cycles'), generating the points anew on it.
    void
    set_up_adaptive_refinement();

    /// Levels an adaptive grid may still refine below its finest cells (0 without adaptation).
    unsigned int
    finer_levels() const;

    /// The explicit time-step limit of heat conduction (at the grid's maximum level).
    void
    check_heat_time_step(bool report = true) const;

    /// The p-wave time-step limit of the stress update (Eq. 20).
    void
    check_stress_time_step(bool report = true) const;

    /// The pressure Poisson equation needs every face the material touches drained or held.
    void
    check_pressure_equation_boundaries(bool initial = true) const;

    /// Reads and checks the checkpoint of 'Checkpoint/Restart from' (before anything is written).
    void
    read_restart();

    /// Continues from the checkpoint read_restart() read: counters, points, models, records.
    void
    restore();

    /// The first output, records and snapshot of a run that does not restart.
    void
    start_output();

    /// Steps to the end time (or until a signal or failure stops the run).
    void
    time_loop();

    /// One step of the physics the scene switches on, from the current time by @p dt.
    void
    advance(double dt);

    /// Stops the run (exit code 4) if the state at the end of the step is not finite.
    void
    check_state();

    /// Probes, the model's record and snapshots due at the current time (the end of a
    /// preparation stage if the step crossed t = 0 from @p previous_time).
    void
    write_due_records(double previous_time);

    /// The field output, if due at the current time (and at the end).
    void
    write_due_output();

    /// The models' failures of the last step: warned about, or the run stopped with a checkpoint.
    void
    report_failures();

    /// A checkpoint on schedule or on a signal (which then stops the run).
    void
    checkpoint_or_stop();

    /// The whole state: header (rank 0) and this rank's points and model states.
    void
    write_checkpoint(const std::string &directory);

    /// The points' and models' states of every rank as one HDF5 file (an HDF5 checkpoint's
    /// state.h5, doc/checkpoints.md).
    void
    write_hdf5_state(const std::string &filename) const;

    /// Restores the points (without an adapted forest), the hydro-mechanics and the models from
    /// an HDF5 checkpoint's state.h5.
    void
    read_hdf5_state(const std::string &filename);

    /// Inserts the points of @p records (checkpoint::PointRecord) into their cells, or with an
    /// adapted forest loads those attached to it; refuses a point in a cell this rank does not
    /// own and a count that differs from the checkpoint's (collective).
    template <class Records>
    void
    insert_points(const Records &records);

    /// Mass, heat, grain mass, the models' summaries and the pressure solver's counts.
    void
    final_report() const;

    /// Nodal mass and temperature, then the VTU output of the current time.
    void
    write_output();

    /// Starts probes and the model's record at the current time (t = 0 or the start).
    void
    start_records();

    /// Appends a row to the model's record.
    void
    record_model() const;

    /// The points, and the microstructure of the probed points, at the current time.
    void
    write_snapshot();

    /// Whether a snapshot falls on the current time.
    bool
    snapshot_due() const;

    /// Ends the timing: the models stop timing and the timer prints its summary (if asked) now.
    /// A run that stops calls it before its exception leaves run(), where the timer could not
    /// print collectively.
    void
    stop_timing();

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
    /// The whole parameter file as parsed (records.h5's attribute "parameters").
    std::string parameter_text;

    std::unique_ptr<State> state;
  };
} // namespace frost
