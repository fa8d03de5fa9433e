#include <frost/base/input_error.h>
#include <frost/io/output_parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace frost
{
  void
  OutputParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    prm.declare_entry("Directory",
                      "output",
                      dealii::Patterns::DirectoryName(),
                      "Directory for all results of the run, relative to the working directory.");
    prm.declare_entry("Overwrite",
                      "false",
                      dealii::Patterns::Bool(),
                      "Whether a run may write into a directory that already holds files. If "
                      "false, such a run stops before writing anything.");
    prm.declare_entry("Format",
                      "vtu",
                      dealii::Patterns::Selection("vtu|hdf5"),
                      "Files of the field output. vtu: solution.pvd and particles.pvd indexing "
                      "one .pvtu and one .vtu piece per rank and output. hdf5: solution.xdmf and "
                      "particles.xdmf indexing one .h5 file per output for all ranks (parallel "
                      "HDF5); ParaView opens the whole run from one .xdmf, h5py reads the .h5 "
                      "files (doc/output.md).");
    prm.declare_entry("Records",
                      "csv",
                      dealii::Patterns::Selection("csv|hdf5"),
                      "How probes and snapshots are recorded. csv: probes.csv and one CSV file per "
                      "snapshot. hdf5: those, and records.h5 beside them, rebuilt at every field "
                      "output: a dataset per probe and per snapshot, with the attributes columns "
                      "and units, and the run's parameter file as an attribute (doc/output.md).");
    prm.declare_entry("Output interval",
                      "0",
                      dealii::Patterns::Double(0.0),
                      "Simulated time between two field outputs (s); 0 writes only the initial and "
                      "the final state.");
    prm.declare_entry(
        "Progress",
        "true",
        dealii::Patterns::Bool(),
        "Print a progress line (step, time, dt, wall time since the time loop began, ETA) "
        "during the run.");
    prm.declare_entry("Probes",
                      "",
                      dealii::Patterns::Anything(),
                      "Lagrangian probes written to probes.csv: 'NAME = x, y; ...'. Each follows "
                      "the material point nearest to its position at t = 0 and records ux, uy, T, "
                      "p, Sl, eps_v, eps_d, sigma_v, sigma_d.");
    prm.declare_entry("Probe interval",
                      "0",
                      dealii::Patterns::Double(0),
                      "Time between probe records (s); 0 records every step.");
    prm.declare_entry(
        "Snapshot times",
        "",
        dealii::Patterns::List(dealii::Patterns::Double(0)),
        "Times (s) at which particles_t=TIME.csv holds every material point (x, y, "
        "ux, uy, T, p, Sl, sxx, syy, sxy). The time steps are shortened to hit them. With DEM "
        "RVEs, the RVE of each probed point is written too, as rve_PROBE_t=TIME_grains.csv, "
        "_contacts.csv and _cell.csv (examples/rve_oedometer/plot_packing.py draws them).");
    prm.declare_entry("Timer summary",
                      "true",
                      dealii::Patterns::Bool(),
                      "Print the wall-time summary of the run's sections at its end.");
    prm.leave_subsection();
  }


  void
  OutputParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Output");
    format         = prm.get("Format") == "hdf5" ? OutputFormat::hdf5 : OutputFormat::vtu;
    records        = prm.get("Records") == "hdf5" ? RecordFormat::hdf5 : RecordFormat::csv;
    directory      = prm.get("Directory");
    overwrite      = prm.get_bool("Overwrite");
    interval       = prm.get_double("Output interval");
    progress       = prm.get_bool("Progress");
    timer_summary  = prm.get_bool("Timer summary");
    probes         = prm.get("Probes");
    probe_interval = prm.get_double("Probe interval");
    snapshot_times = dealii::Utilities::string_to_double(
        dealii::Utilities::split_string_list(prm.get("Snapshot times")));
    std::sort(snapshot_times.begin(), snapshot_times.end());
    prm.leave_subsection();
    if (directory.empty())
      throw InputError("Entry 'Output/Directory' is empty: give the directory for the results.");
  }


  void
  prepare_output_directory(const OutputParameters &parameters, MPI_Comm comm)
  {
    namespace fs = std::filesystem;
    std::string error;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      const fs::path  dir(parameters.directory);
      std::error_code ec;
      if (fs::exists(dir, ec))
      {
        if (!fs::is_directory(dir, ec))
          error = "Output directory '" + parameters.directory +
                  "' exists and is not a directory. Choose another 'Output/Directory'.";
        else if (!fs::is_empty(dir, ec) && !parameters.overwrite)
          error = "Output directory '" + parameters.directory +
                  "' already holds results of an earlier run. Choose another "
                  "'Output/Directory', remove it, or set 'Output/Overwrite = true'.";
      }
      else if (!fs::create_directories(dir, ec) || ec)
        error = "Cannot create output directory '" + parameters.directory + "': " + ec.message();
    }
    error = dealii::Utilities::MPI::broadcast(comm, error, 0);
    if (!error.empty())
      throw InputError(error);
  }
} // namespace frost
