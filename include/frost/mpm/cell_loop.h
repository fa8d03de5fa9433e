#pragma once

#include <frost/mpm/background_grid.h>

namespace frost
{
  namespace mpm
  {
    /**
     * Calls @p f(cell, points_in_cell) for every locally owned cell of the grid's DoFHandler that
     * holds material points. @p points may be const (reading) or not (writing the properties).
     * The one loop every particle-grid transfer goes through.
     */
    template <int dim, class Points, class Function>
    void
    for_each_cell_with_points(const BackgroundGrid<dim> &grid, Points &points, Function &&f)
    {
      for (const auto &cell : grid.dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        auto range = points.particle_handler.particles_in_cell(cell);
        if (range.begin() == range.end())
          continue;
        f(cell, range);
      }
    }
  } // namespace mpm
} // namespace frost
