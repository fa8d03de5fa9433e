// The consolidating, heated column (case 3, shortened) on all ranks and, on rank 0 alone, on one
// rank, with the distributed PPE solve and rank-dependent sums ('Grid/Rank-independent results =
// false'; coupling/rank_independence tests the default): the probe values agree to 1e-8 of each
// field's magnitude (the PPE is solved to a relative residual of 1e-12 here).
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <frost_tests.h>

#include "consolidation_tools.h"

namespace
{
  void
  run(const std::string &directory, MPI_Comm comm)
  {
    std::string text = consolidation::column(directory,
                                             10e3,
                                             50,
                                             0.02,
                                             1e-4,
                                             "",
                                             "subsection Hydraulics\n  set Solver tolerance = "
                                             "1e-12\nend\n"
                                             "subsection Grid\n  set Rank-independent results = "
                                             "false\nend\n");
    text.erase(0, text.find('\n') + 1); // 'set Scene' belongs to the executable
    dealii::ParameterHandler prm;
    frost::Scene<2>::declare_parameters(prm);
    prm.parse_input_from_string(text);
    frost::Scene<2>(prm, comm).run();
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int rank  = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
  const unsigned int ranks = dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  run("parallel", MPI_COMM_WORLD);
  if (rank == 0)
  {
    run("serial", MPI_COMM_SELF);
    auto parallel = consolidation::read_csv("parallel/probes.csv");
    auto serial   = consolidation::read_csv("serial/probes.csv");
    frost_tests::check(parallel.size() == serial.size() && parallel["time"].size() == 201 &&
                           serial["time"].size() == 201,
                       "both runs recorded 201 probe rows of the same fields");
    double worst = 0;
    for (const auto &[name, values] : serial)
    {
      double scale = 0;
      for (const double v : values)
        scale = std::max(scale, std::abs(v));
      for (std::size_t k = 0; k < values.size() && k < parallel[name].size(); ++k)
        if (scale > 0)
          worst = std::max(worst, std::abs(values[k] - parallel[name][k]) / scale);
    }
    frost_tests::check(worst <= 1e-8,
                       std::to_string(ranks) +
                           " ranks against one: probe values agree to 1e-8 of their magnitude");
    return frost_tests::finish();
  }
  return 0;
}
