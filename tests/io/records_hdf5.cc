// 'Output/Records = hdf5': the quickstart (examples/quickstart) reduced to one point per cell,
// 60-grain RVEs and 0.04 s of freezing, with snapshots at 0.02 and 0.04 s. records.h5, read with
// the HDF5 library alone, holds the records the CSV files hold, value for value:
// - a dataset per probe, /probes/NAME, with the time and the probe's fields of probes.csv;
// - the model's record, /rves, with the rows of rves.csv;
// - a group per snapshot time, with the points (/snapshots/t=TIME/particles) and the RVE of
//   every probe (grains, contacts, cell); the RVEs hold the 60 grains of the packing;
// - every dataset names its columns and gives each a unit, and the file holds the parameter
//   file of the run;
// and the records are not changed by it: probes.csv is byte for byte that of 'Records = csv'.
// The run writes its fields with 'Output/Format = hdf5' as examples/quickstart/quickstart_hdf5.prm
// does, and the example's reader, plot_hdf5.py (h5py), run on it, prints the last output's
// temperatures and the last probe record that Frost's files hold.
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <iostream>
#include <scene_runs.h>

#include "hdf5_reading.h"

namespace
{
  std::string
  scene(const std::string &directory, const std::string &records, const std::string &format)
  {
    return frost_tests::example_scene("quickstart/quickstart.prm") +
           "subsection Simulation control\n  set End time = 0.04\nend\n"
           "subsection Material points\n  set Points per cell direction = 1\nend\n"
           "subsection DEM RVE\n  subsection Packing\n    set Number of grains = 60\n  end\nend\n"
           "subsection Output\n  set Directory = " +
           directory + "\n  set Output interval = 0.02\n  set Progress = false\n" +
           "  set Timer summary = false\n  set Snapshot times = 0.02, 0.04\n  set Records = " +
           records + "\n  set Format = " + format + "\nend\n";
  }

  /// A CSV file: its header, and its values row by row.
  struct Csv
  {
    std::vector<std::string> columns;
    std::vector<double>      values;
    std::size_t              n_rows = 0;
  };

  Csv
  read_csv(const std::string &file)
  {
    Csv           t;
    std::ifstream in(file);
    std::string   line;
    std::getline(in, line);
    t.columns = dealii::Utilities::split_string_list(line, ',');
    while (std::getline(in, line))
    {
      for (const auto &cell : dealii::Utilities::split_string_list(line, ','))
        t.values.push_back(std::stod(cell));
      ++t.n_rows;
    }
    return t;
  }

  /// Whether dataset @p path of records.h5 holds table @p csv (the columns @p columns of it, or
  /// all), with a unit for every column.
  bool
  holds(const std::string              &h5,
        const std::string              &path,
        const Csv                      &csv,
        const std::vector<std::size_t> &columns,
        const std::vector<std::string> &names)
  {
    std::size_t n_columns = 0;
    const auto  values    = hdf5_reading::read_dataset(h5, path, n_columns);
    if (csv.n_rows == 0 || n_columns != columns.size() || values.size() != csv.n_rows * n_columns)
      return false;
    for (std::size_t r = 0; r < csv.n_rows; ++r)
      for (std::size_t c = 0; c < columns.size(); ++c)
        if (values[r * n_columns + c] != csv.values[r * csv.columns.size() + columns[c]])
          return false;
    std::string joined;
    for (const auto &n : names)
      joined += (joined.empty() ? "" : ",") + n;
    const auto units =
        dealii::Utilities::split_string_list(hdf5_reading::string_attribute(h5, path, "units"),
                                             ',');
    bool all_units = units.size() == names.size();
    for (const auto &u : units)
      all_units = all_units && !u.empty();
    return hdf5_reading::string_attribute(h5, path, "columns") == joined && all_units;
  }

  bool
  holds_all(const std::string &h5, const std::string &path, const Csv &csv)
  {
    std::vector<std::size_t> all(csv.columns.size());
    for (std::size_t c = 0; c < all.size(); ++c)
      all[c] = c;
    return holds(h5, path, csv, all, csv.columns);
  }
} // namespace


int
main(int argc, char **argv)
{
  namespace fs = std::filesystem;
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  fs::remove_all("h5");
  fs::remove_all("csv");
  frost_tests::run_scene(scene("h5", "hdf5", "hdf5"), MPI_COMM_WORLD);
  frost_tests::run_scene(scene("csv", "csv", "vtu"), MPI_COMM_WORLD);
  frost_tests::check(fs::exists("h5/records.h5") && !fs::exists("csv/records.h5") &&
                         !fs::exists("h5/records.h5.tmp"),
                     "records.h5 is written with 'Records = hdf5' only, and no temporary is left");
  frost_tests::check(frost_tests::read_file("h5/probes.csv") ==
                         frost_tests::read_file("csv/probes.csv"),
                     "probes.csv is the same with either");

  const std::string h5     = "h5/records.h5";
  const Csv         probes = read_csv("h5/probes.csv");
  std::cout << "probes.csv: " << probes.n_rows << " records of " << probes.columns.size()
            << " columns" << std::endl;
  for (const std::string name : {"M0", "M1", "M2", "S0", "S1"})
  {
    std::vector<std::size_t> columns{0};
    std::vector<std::string> names{"time"};
    for (std::size_t c = 1; c < probes.columns.size(); ++c)
      if (probes.columns[c].rfind(name + ":", 0) == 0)
      {
        columns.push_back(c);
        names.push_back(probes.columns[c].substr(name.size() + 1));
      }
    frost_tests::check(names.size() == 10 && holds(h5, "/probes/" + name, probes, columns, names),
                       "/probes/" + name + " holds its 9 fields of probes.csv and the time");
  }
  frost_tests::check(holds_all(h5, "/rves", read_csv("h5/rves.csv")), "/rves holds rves.csv");

  for (const std::string t : {"0.02", "0.04"})
  {
    const std::string group     = "/snapshots/t=" + t;
    const Csv         particles = read_csv("h5/particles_t=" + t + ".csv");
    frost_tests::check(holds_all(h5, group + "/particles", particles),
                       group + "/particles holds the " + std::to_string(particles.n_rows) +
                           " points of particles_t=" + t + ".csv");
    for (const std::string probe : {"M0", "M1", "M2", "S0", "S1"})
    {
      const std::string prefix = "h5/rve_" + probe + "_t=" + t;
      bool              all    = true;
      for (const std::string part : {"grains", "contacts", "cell"})
        all = all && holds_all(h5,
                               group + "/rve_" + probe + "/" + part,
                               read_csv(prefix + "_" + part + ".csv"));
      frost_tests::check(all && read_csv(prefix + "_grains.csv").n_rows == 60 &&
                             read_csv(prefix + "_cell.csv").n_rows == 1,
                         group + "/rve_" + probe +
                             " holds the 60 grains, the contacts and the "
                             "cell of its snapshot files");
    }
  }
  const std::string parameters = hdf5_reading::string_attribute(h5, "/", "parameters");
  frost_tests::check(parameters.find("set End time") != std::string::npos &&
                         parameters.find("0.04") != std::string::npos &&
                         parameters.find("set Number of grains") != std::string::npos,
                     "records.h5 holds the parameter file of the run");

  // The example's reader on this run (six outputs, from the preparation stage's start at
  // t = -0.05 s on): its lines against the files' values.
  const auto  plot = frost_tests::run_command("/usr/bin/python3 " + std::string(FROST_SOURCE_DIR) +
                                             "/examples/quickstart/plot_hdf5.py h5 h5/figure.png");
  std::size_t n_columns = 0;
  const auto  T         = hdf5_reading::read_dataset("h5/particles-00005.h5", "T", n_columns);
  const auto  last      = [&](const std::string &column)
  {
    for (std::size_t c = 0; c < probes.columns.size(); ++c)
      if (probes.columns[c] == column)
        return probes.values[(probes.n_rows - 1) * probes.columns.size() + c];
    return 0.0;
  };
  char expected[400];
  std::snprintf(expected,
                sizeof(expected),
                "last output: particles-00005.h5 at t = 0.04 s, %zu points, T from %.4f to %.4f C\n"
                "probes: %zu records, S0 uy = %.6e m and M0 T = %.6f C at t = %g s\n",
                T.size(),
                *std::min_element(T.begin(), T.end()),
                *std::max_element(T.begin(), T.end()),
                probes.n_rows,
                last("S0:uy"),
                last("M0:T"),
                last("time"));
  std::cout << "plot_hdf5.py printed:\n" << plot.output;
  frost_tests::check(plot.status == 0 && plot.output.rfind(expected, 0) == 0 &&
                         fs::exists("h5/figure.png"),
                     "plot_hdf5.py reads the last output and the probes as they are in the files, "
                     "and draws its figure");
  return frost_tests::finish();
}
