#pragma once

#include <deal.II/base/mpi.h>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  /// The files of the field output ('Output/Format').
  enum class OutputFormat
  {
    vtu, ///< VTU pieces per rank with .pvtu and .pvd indices (VtuOutput)
    hdf5 ///< one HDF5 file per output for all ranks, with .xdmf indices (Hdf5Output)
  };

  /// How probes and RVE snapshots are recorded ('Output/Records').
  enum class RecordFormat
  {
    csv, ///< probes.csv and one CSV file per snapshot
    hdf5 ///< the CSV files and records.h5: a dataset per probe and per snapshot
  };

  /**
   * Subsection "Output": where and how often a run writes its results, and what it prints.
   */
  struct OutputParameters
  {
    OutputFormat format        = OutputFormat::vtu;
    RecordFormat records       = RecordFormat::csv;
    std::string  directory     = "output";
    bool         overwrite     = false;
    double       interval      = 0.0;
    bool         progress      = true;
    bool         timer_summary = true;
    /// "NAME = x, y; ..." as given (parsed by Probes).
    std::string         probes;
    double              probe_interval = 0.0;
    std::vector<double> snapshot_times;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * Creates the output directory. Refuses (frost::InputError, nothing written) if it already holds
   * files and @p overwrite is false, so a run never silently replaces an earlier run's results.
   * Collective: rank 0 decides and creates, every rank gets the same outcome.
   */
  void
  prepare_output_directory(const OutputParameters &parameters, MPI_Comm comm);
} // namespace frost
