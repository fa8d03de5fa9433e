// 'Output/Format = hdf5' on a heated, loaded, drained column (the thermo-consolidation of
// doc/mpm.md, shortened), read back from the files alone with the HDF5 library, as h5py would:
// - particles.xdmf and solution.xdmf index the three outputs (t = 0, 0.005, 0.01 s), each in one
//   .h5 file for all ranks that exists;
// - the particle files hold every point, once, with the fields of the VTU output; the grains'
//   volume sum (1 - n) V is the same in every output (Eq. 1: the grains are conserved), and the
//   temperatures lie between the initial 0 C and the heated top's 10 C, at the points and at the
//   grid's nodes;
// - the values printed, point by point in the order of their positions, are the same on one
//   rank and on two (the .mpirun=1 and .mpirun=2 outputs are identical).
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <frost_tests.h>
#include <iostream>
#include <numeric>
#include <regex>
#include <scene_runs.h>

#include "consolidation_tools.h"
#include "hdf5_reading.h"

namespace
{
  std::vector<double>
  read_column(const std::string &file, const std::string &name, const std::size_t expected_columns)
  {
    std::size_t n_columns = 0;
    auto        values    = hdf5_reading::read_dataset(file, name, n_columns);
    frost_tests::check(!values.empty() && n_columns == expected_columns,
                       file + " holds dataset " + name + " with " +
                           std::to_string(expected_columns) + " column(s)");
    return values;
  }
} // namespace


int
main(int argc, char **argv)
{
  namespace fs = std::filesystem;
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           world = MPI_COMM_WORLD;
  const bool root = dealii::Utilities::MPI::this_mpi_process(world) == 0;
  if (root)
    fs::remove_all("run");
  MPI_Barrier(world);
  frost_tests::run_scene(
      frost_tests::without_scene_line(consolidation::column(
          "run",
          10e3,
          10,
          0.01,
          1e-4,
          "",
          "subsection Output\n  set Format = hdf5\n  set Output interval = 0.005\n"
          "end\n")),
      world);
  if (!root)
    return 0;

  // The indices: three outputs, each file present.
  for (const std::string index : {"particles", "solution"})
  {
    const std::string        xdmf = frost_tests::read_file("run/" + index + ".xdmf");
    std::vector<std::string> times, files;
    const std::regex         time_value("<Time Value=\"([^\"]*)\"");
    const std::regex         h5_file("([a-z]+-[0-9]{5}\\.h5):/");
    for (std::sregex_iterator it(xdmf.begin(), xdmf.end(), time_value), end; it != end; ++it)
      times.push_back((*it)[1]);
    for (std::sregex_iterator it(xdmf.begin(), xdmf.end(), h5_file), end; it != end; ++it)
      if (std::find(files.begin(), files.end(), (*it)[1]) == files.end())
        files.push_back((*it)[1]);
    bool all_there = files.size() == 3;
    for (const auto &f : files)
      all_there = all_there && fs::exists("run/" + f);
    frost_tests::check(times == std::vector<std::string>{"0", "0.005", "0.01"} && all_there,
                       index + ".xdmf indexes the outputs at t = 0, 0.005, 0.01 s, each in one .h5 "
                               "file that exists");
    frost_tests::check(!fs::exists("run/" + index + "-00000.0000.vtu"),
                       "no VTU pieces are written");
    // What ParaView's XDMF reader does: every DataItem names a dataset of the size it gives.
    const std::regex item(
        "<DataItem Dimensions=\"([0-9]+) ([0-9]+)\"[^>]*>\\s*([^<\\s]+):/([^<\\s]+)\\s*<");
    std::size_t n_items = 0, n_matching = 0;
    for (std::sregex_iterator it(xdmf.begin(), xdmf.end(), item), end; it != end; ++it, ++n_items)
    {
      std::size_t n_columns = 0;
      const auto  values =
          hdf5_reading::read_dataset("run/" + (*it)[3].str(), (*it)[4].str(), n_columns);
      if (n_columns == std::stoul((*it)[2]) && values.size() == std::stoul((*it)[1]) * n_columns)
        ++n_matching;
    }
    frost_tests::check(n_items > 0 && n_matching == n_items,
                       index + ".xdmf: each of its " + std::to_string(n_items) +
                           " data items is a dataset of the dimensions it gives");
    if (index == "particles")
    {
      // The fields of doc/output.md, each an attribute of the points.
      bool all = true;
      for (const char *name : {"id",         "material_id",
                               "volume",     "initial_volume",
                               "solid_mass", "liquid_mass",
                               "T",          "p",
                               "Sl",         "porosity",
                               "v_s",        "v_l",
                               "u",          "gimp_half_length",
                               "grad_T",     "grad_p",
                               "sxx",        "syy",
                               "sxy",        "exx",
                               "eyy",        "exy",
                               "rve"})
        all =
            all && xdmf.find("<Attribute Name=\"" + std::string(name) + "\"") != std::string::npos;
      frost_tests::check(all, "particles.xdmf gives the points the 23 fields of the VTU output");
    }
  }

  // The points of each output.
  double grains_0 = 0;
  for (const std::string output : {"00000", "00001", "00002"})
  {
    const std::string file     = "run/particles-" + output + ".h5";
    const auto        nodes    = read_column(file, "nodes", 2);
    const auto        volume   = read_column(file, "volume", 1);
    const auto        porosity = read_column(file, "porosity", 1);
    const auto        T        = read_column(file, "T", 1);
    const auto        p        = read_column(file, "p", 1);
    const auto        u        = read_column(file, "u", 3);
    read_column(file, "sxy", 1);
    read_column(file, "v_l", 3);
    read_column(file, "rve", 1);
    const std::size_t n      = volume.size();
    double            grains = 0;
    for (std::size_t k = 0; k < n; ++k)
      grains += (1 - porosity[k]) * volume[k];
    if (output == "00000")
      grains_0 = grains;
    frost_tests::check(n == 200 && nodes.size() == 2 * n, output + ": 200 points");
    // The fields are single precision (deal.II's output patches hold floats): the 200 products
    // of rounded volumes and porosities, each off by at most 2^-23 relative, sum to within 1e-6.
    frost_tests::check_close(output + ": grain volume sum (m^3/m)", grains, grains_0, 1e-6);
    frost_tests::check(*std::min_element(T.begin(), T.end()) >= -1e-12 &&
                           *std::max_element(T.begin(), T.end()) <= 10 + 1e-12,
                       output + ": point temperatures within [0, 10] C");
    // Every 25th point from the bottom: the same values on any number of ranks.
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(),
              order.end(),
              [&](std::size_t a, std::size_t b)
              {
                return std::make_pair(nodes[2 * a + 1], nodes[2 * a]) <
                       std::make_pair(nodes[2 * b + 1], nodes[2 * b]);
              });
    for (std::size_t k = 0; k < n; k += 25)
    {
      const std::size_t i = order[k];
      std::printf("  %s x = %.6f y = %.6f: T = %.6e C, p = %.6e Pa, uy = %.6e m\n",
                  output.c_str(),
                  nodes[2 * i],
                  nodes[2 * i + 1],
                  T[i],
                  p[i],
                  u[3 * i + 1]);
    }
  }
  {
    const auto T = read_column("run/solution-00002.h5", "T", 1);
    frost_tests::check(*std::min_element(T.begin(), T.end()) >= -1e-9 &&
                           *std::max_element(T.begin(), T.end()) <= 10 + 1e-9 &&
                           *std::max_element(T.begin(), T.end()) > 1,
                       "nodal temperatures of the grid's last output within [0, 10] C");
  }
  return frost_tests::finish();
}
