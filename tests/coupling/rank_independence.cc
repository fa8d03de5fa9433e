// Results do not depend on the number of ranks ('Grid/Rank-independent results', the default):
// the cyclic thermal scene (paper Sec. 6.2, examples/cyclic_thermal/mpm_dem.prm) reduced to 1 m
// cells, 60-grain RVEs and 0.3 s, with heat conduction from the line source, Darcy flow, the PPE
// and an RVE at every point, run on two ranks and on one, writes byte-identical probes.csv and
// rves.csv (the points migrate between the ranks' cells, the RVEs between the ranks' pools).
// The same pair of runs with 'Rank-independent results = false' shows that the comparison is
// sensitive: there the rank-dependent order of the sums changes the results.
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <iostream>
#include <sstream>

#include "consolidation_tools.h"

namespace
{
  void
  run(const std::string &directory, const bool rank_independent, MPI_Comm comm)
  {
    dealii::ParameterHandler prm;
    prm.declare_entry("Scene", "mpm");
    frost::Scene<2>::declare_parameters(prm);
    prm.parse_input(std::string(FROST_SOURCE_DIR) + "/examples/cyclic_thermal/mpm_dem.prm");
    prm.parse_input_from_string(
        std::string("subsection Grid\n  set Cells = 12, 9\n  set Rank-independent results = ") +
        (rank_independent ? "true" : "false") +
        "\nend\n"
        "subsection Simulation control\n  set End time = 0.3\nend\n"
        "subsection DEM RVE\n  subsection Packing\n    set Number of grains = 60\n  end\nend\n"
        "subsection Output\n  set Directory = " +
        directory +
        "\n  set Output interval = 0\n  set Progress = false\n  set Timer summary = false\n"
        "  set Snapshot times =\nend\n"
        "subsection Checkpoint\n  set Interval = 0\nend\n");
    std::ostringstream log;
    auto              *previous = std::cout.rdbuf(log.rdbuf());
    frost::Scene<2>(prm, comm).run();
    std::cout.rdbuf(previous);
  }

  /// Largest |a - b| / max |a| over the columns of two probe files.
  double
  deviation(const std::string &a_file, const std::string &b_file)
  {
    const auto a = consolidation::read_csv(a_file), b = consolidation::read_csv(b_file);
    double     worst = 0;
    for (const auto &[field, values] : a)
    {
      double scale = 0;
      for (const double v : values)
        scale = std::max(scale, std::abs(v));
      const auto &other = b.at(field);
      if (scale > 0 && other.size() == values.size())
        for (std::size_t k = 0; k < values.size(); ++k)
          worst = std::max(worst, std::abs(values[k] - other[k]) / scale);
    }
    return worst;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
  AssertThrow(dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD) == 2,
              dealii::ExcMessage("run on two ranks"));

  for (const bool independent : {true, false})
  {
    const std::string tag = independent ? "independent" : "dependent";
    run("two_" + tag, independent, MPI_COMM_WORLD);
    if (root)
      run("one_" + tag, independent, MPI_COMM_SELF);
    MPI_Barrier(MPI_COMM_WORLD);
    if (!root)
      continue;
    const bool probes = frost_tests::read_file("one_" + tag + "/probes.csv") ==
                        frost_tests::read_file("two_" + tag + "/probes.csv");
    const bool rves = frost_tests::read_file("one_" + tag + "/rves.csv") ==
                      frost_tests::read_file("two_" + tag + "/rves.csv");
    const double d = deviation("one_" + tag + "/probes.csv", "two_" + tag + "/probes.csv");
    if (independent)
    {
      frost_tests::check(probes && rves && d == 0,
                         "rank-independent: probes.csv and rves.csv of 2 ranks and 1 rank are "
                         "byte-identical");
      frost_tests::check(frost_tests::read_file("one_" + tag + "/probes.csv").size() > 1000,
                         "rank-independent: the probe file holds the run");
    }
    else
      frost_tests::check(!probes && d > 0,
                         "rank-dependent sums: 2 ranks and 1 rank differ (the comparison above "
                         "detects a difference)");
  }
  if (root)
    return frost_tests::finish();
  return 0;
}
