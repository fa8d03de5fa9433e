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
  /**
   * Subsection "Output": where and how often a run writes its results, and what it prints.
   */
  struct OutputParameters
  {
    std::string directory     = "output";
    bool        overwrite     = false;
    double      interval      = 0.0;
    bool        progress      = true;
    bool        timer_summary = true;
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
