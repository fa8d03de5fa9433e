// A single RVE frozen and thawed in a fixed cell (RVE laboratory, 'Freezing condition = constant
// volume', 'Thaw = true'): S_c rises from 0 to 0.3 and falls back to 0.
// - bonds form as soon as S_c rises, and more of them as it grows;
// - the grains grow with the ice (Eq. 45) in a cell that cannot heave, so the compressive mean
//   stress (the heave pressure) rises with every increment of S_c, to more than ten times the
//   confinement at S_c = 0.3;
// - as S_c falls the bonds weaken (Eq. 48) and break, and at S_c = 0 every bond has melted or
//   broken: intact 0, melted + broken = formed;
// - the grains shrink back, and the mean stress returns to the confinement within 10%;
// - the cell does not deform (eps_v = 0 throughout).
#include <cmath>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  struct Row
  {
    std::string                   stage;
    std::map<std::string, double> value;
  };

  std::vector<Row>
  read_rows(const std::string &file)
  {
    std::ifstream            in(file);
    std::string              line, cell;
    std::vector<std::string> names;
    std::vector<Row>         rows;
    std::getline(in, line);
    for (std::istringstream s(line); std::getline(s, cell, ',');)
      names.push_back(cell);
    while (std::getline(in, line))
    {
      Row                row;
      std::istringstream s(line);
      for (unsigned int k = 0; k < names.size() && std::getline(s, cell, ','); ++k)
        if (k == 0)
          row.stage = cell;
        else
          row.value[names[k]] = std::stod(cell);
      rows.push_back(row);
    }
    return rows;
  }
} // namespace


int
main()
{
  std::ofstream("freeze_thaw.prm") << "set Scene = rve laboratory\n"
                                      "subsection RVE laboratory\n"
                                      "  set Test                = none\n"
                                      "  set Ice saturation      = 0.3\n"
                                      "  set Freezing increments = 30\n"
                                      "  set Freezing condition  = constant volume\n"
                                      "  set Thaw                = true\n"
                                      "  set Output every        = 1\n"
                                      "  set Snapshots           = false\n"
                                      "end\n"
                                      "subsection DEM RVE\n"
                                      "  subsection Packing\n"
                                      "    set Number of grains = 100\n"
                                      "  end\n"
                                      "  subsection Increment\n"
                                      "    set DEM steps per increment = 20\n"
                                      "    set Relaxation steps        = 20\n"
                                      "  end\n"
                                      "end\n"
                                      "subsection Output\n"
                                      "  set Directory     = results\n"
                                      "  set Overwrite     = true\n"
                                      "  set Progress      = false\n"
                                      "  set Timer summary = false\n"
                                      "end\n";
  const auto run = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " freeze_thaw.prm");
  frost_tests::check(run.status == 0, "the freeze-thaw laboratory runs");
  const auto rows = read_rows("results/rve_test.csv");
  if (rows.size() != 61)
  {
    frost_tests::check(false, "rve_test.csv holds the prepared state and 60 increments");
    return frost_tests::finish();
  }

  const double p0         = -rows[0].value.at("sigma_v");
  bool         bonds_grow = true, pressure_rises = true, fixed_cell = true;
  for (unsigned int k = 1; k <= 30; ++k)
  {
    bonds_grow &= rows[k].value.at("formed") >= rows[k - 1].value.at("formed") &&
                  rows[k].value.at("bonds") > 0;
    pressure_rises &= -rows[k].value.at("sigma_v") > -rows[k - 1].value.at("sigma_v");
  }
  for (const auto &r : rows)
    fixed_cell &= std::abs(r.value.at("eps_v")) < 1e-12;
  const Row   &frozen = rows[30], &thawed = rows[60];
  const double p_frozen = -frozen.value.at("sigma_v"), p_thawed = -thawed.value.at("sigma_v");

  frost_tests::check(rows[1].value.at("bonds") > 0 && bonds_grow,
                     "bonds form from the first increment of S_c and their number grows");
  frost_tests::check(pressure_rises && p_frozen > 10 * p0,
                     "the heave pressure rises with S_c: " + frost_tests::sig(p_frozen / p0, 3) +
                         " times the confinement at S_c = 0.3 (bound: more than 10)");
  bool weaken = true;
  for (unsigned int k = 31; k <= 60; ++k)
    weaken &= -rows[k].value.at("sigma_v") < -rows[k - 1].value.at("sigma_v");
  frost_tests::check(weaken, "the pressure falls with every thawing increment");
  const double formed = thawed.value.at("formed"), gone = thawed.value.at("melted") +
                                                          thawed.value.at("broken_tension") +
                                                          thawed.value.at("broken_shear");
  frost_tests::check(thawed.value.at("bonds") == 0 && gone == formed && formed > 0,
                     "at S_c = 0 no bond is left: melted + broken = formed");
  frost_tests::check(thawed.value.at("broken_tension") + thawed.value.at("broken_shear") >
                         frozen.value.at("broken_tension") + frozen.value.at("broken_shear"),
                     "bonds weakened by the falling S_c break during the thaw");
  frost_tests::check(std::abs(p_thawed - p0) < 0.1 * p0,
                     "thawed, the mean stress returns to the confinement within 10%");
  frost_tests::check(fixed_cell, "the cell does not deform");
  return frost_tests::finish();
}
