// The level-function indicator of 'Grid/Adaptive refinement' (issue 19): an expression of x, y
// and t whose value at a cell's centre, rounded down and capped at 'Maximum level', is the least
// level the cell is refined to and kept at. A column of 4 x 10 cells of 0.1 m, the function
//   t < 0.01: level 1 above y = 0.5, level 2 (3, capped) above y = 0.6 for x < 0.2;
//   t >= 0.01: the same with 0.7 and 0.8,
// and no other indicator. Checked on every cell:
// - the initial grid ('Initial cycles = 2') is that of the function at t = 0: each cell's level
//   is the capped floor of the function at its centre, none finer, none coarser;
// - the grid holds it while the function does not change (no cell is coarsened below it, and
//   none refined beyond it: the adaptations change nothing);
// - once the function falls at t = 0.01, the cells it gives up are coarsened back, one level per
//   adaptation, to the new grid of the function.
// Printed: the cells per level at each stage (the same on 1 and 2 ranks).
#include <frost/mpm/adaptive_refinement.h>

#include <cmath>
#include <frost_tests.h>
#include <iostream>
#include <string>
#include <vector>

#include "scene_parts.h"

using namespace frost;

namespace
{
  constexpr int dim = 2;

  const char *scene_text = R"(
subsection Grid
  set Lower corner = 0, 0
  set Upper corner = 0.4, 1
  set Cells        = 4, 10
  subsection Adaptive refinement
    set Indicators     = level function
    set Level function = (y > 0.5 + 0.2 * (t >= 0.01)) * (1 + 2 * (x < 0.2) * (y > 0.6 + 0.2 * (t >= 0.01)))
    set Minimum level  = 0
    set Maximum level  = 2
    set Initial cycles = 2
  end
end
subsection Material points
  set Points per cell direction = 2
end
subsection Hydraulics
  set Enabled = true
end
)";

  /// The level the function asks at @p x and time @p t (the test's own reading of it).
  int
  target(const dealii::Point<dim> &x, const double t)
  {
    const double shift = t >= 0.01 ? 0.2 : 0.0;
    const double f     = (x[1] > 0.5 + shift) * (1 + 2 * (x[0] < 0.2) * (x[1] > 0.6 + shift));
    return std::min(2, static_cast<int>(std::floor(f)));
  }

  /// The number of cells (all ranks) whose level differs from the target, and the cells per
  /// level.
  std::pair<unsigned long long, std::vector<unsigned long long>>
  compare(const mpm::BackgroundGrid<dim> &grid, const double t)
  {
    unsigned long long              wrong = 0;
    std::vector<unsigned long long> per_level(3, 0);
    for (const auto &cell : grid.triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
      {
        wrong += cell->level() != target(cell->center(), t);
        ++per_level[std::min(2, cell->level())];
      }
    wrong = dealii::Utilities::MPI::sum(wrong, MPI_COMM_WORLD);
    for (auto &n : per_level)
      n = dealii::Utilities::MPI::sum(n, MPI_COMM_WORLD);
    return {wrong, per_level};
  }

  void
  report(const std::string &stage, const mpm::BackgroundGrid<dim> &grid, const double t)
  {
    const auto [wrong, per_level] = compare(grid, t);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      return;
    frost_tests::check(wrong == 0,
                       stage + ": every cell is at the level of the function at its centre (" +
                           std::to_string(wrong) + " are not)");
    std::cout << stage << ": cells at levels 0, 1, 2: " << per_level[0] << ", " << per_level[1]
              << ", " << per_level[2] << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  scene_parts::Scene<dim>                  scene(scene_text);
  const auto                              &P = scene.parameters.grid.adaptive;
  mpm::AdaptiveRefinement<dim>             adaptive(scene.grid, scene.points, P, 2);
  adaptive.set_material(scene.parameters.material);
  adaptive.adapt_initial_grid(
      0.0,
      [&]() { scene.points.generate(scene.parameters.points, scene.parameters.material); });
  report("initial grid, t = 0", scene.grid, 0.0);

  bool changed = false;
  for (const double t : {0.002, 0.004, 0.006})
    changed |= adaptive.adapt(t);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    frost_tests::check(!changed, "three adaptations before t = 0.01 change nothing");
  report("t = 0.006", scene.grid, 0.006);

  unsigned int adaptations = 0;
  for (const double t : {0.01, 0.012, 0.014})
    adaptations += adaptive.adapt(t) ? 1 : 0;
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    frost_tests::check(adaptations == 2,
                       "after the function falls, two adaptations coarsen the grid (level 2 to "
                       "0) and the third changes nothing (" +
                           std::to_string(adaptations) + " changed it)");
  report("t = 0.014", scene.grid, 0.014);
  return frost_tests::finish();
}
