#pragma once

#include <array>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  namespace mpm
  {
    /**
     * Subsection "Grid/Adaptive refinement": which cells of the p4est forest are refined or
     * coarsened during a run, how far, and how often. Every indicator is evaluated per cell from
     * the points in it, so that the flags (and the grid) do not depend on the partition.
     */
    struct AdaptiveRefinementParameters
    {
      enum class Indicator
      {
        temperature_gradient,    ///< (max T - min T of the cell's points) / cell size above a value
        ice_saturation_band,     ///< some point of the cell has S_c inside the band: the front
        ice_saturation_gradient, ///< (max S_c - min S_c) / cell size above a value
        strain,                  ///< largest accumulated strain norm of the cell's points
        region,                  ///< an expression of x, y, t nonzero at the cell's centre
        level_function,          ///< an expression of x, y, t: the least level at the centre
        pore_pressure_gradient   ///< (max p - min p of the cell's points) / cell size above a value
      };

      /// Empty: the grid does not adapt.
      std::vector<Indicator> indicators;
      double                 temperature_gradient    = 5;
      std::array<double, 2>  ice_saturation_band     = {{0.02, 0.98}};
      double                 ice_saturation_gradient = 0.5;
      double                 strain                  = 1e-2;
      double                 pore_pressure_gradient  = 1e5;
      std::string            region                  = "0";
      /// Its value at a cell's centre, rounded down, is the least level the cell is kept at.
      std::string level_function = "0";
      /// Levels of the forest, 0 being the cells of 'Grid/Cells'.
      unsigned int minimum_level = 0, maximum_level = 0;
      /// A cell is coarsened when every indicator is below this fraction of its threshold (the
      /// band and the region: when none of the cell's points is in the band or the region).
      double       coarsening_fraction = 0.5;
      unsigned int interval            = 100;
      unsigned int initial_cycles      = 0;
      /// Points of a refined cell are split to keep 'Points per cell direction'.
      bool split_points = true;
      bool merge_points = false;
      /// Keep the cells at a fixed temperature at the maximum level from the start.
      bool refine_at_fixed_temperatures = true;

      bool
      enabled() const
      {
        return !indicators.empty();
      }

      bool
      uses(Indicator i) const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Reads the subsection; @p global_refinements is that of the grid (checked against the
      /// levels). @p dim selects the variables of the region expression.
      void
      parse_parameters(dealii::ParameterHandler &prm, unsigned int global_refinements, int dim);
    };
  } // namespace mpm
} // namespace frost
