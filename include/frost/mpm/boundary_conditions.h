#pragma once

#include <frost/base/expression.h>
#include <frost/mpm/background_grid.h>

#include <deal.II/base/point.h>

#include <memory>
#include <string>
#include <vector>

namespace frost
{
  namespace mpm
  {
    /**
     * Where a boundary condition acts: a face of the grid's box (by name, left right bottom top
     * (front back in 3D), or by boundary id 0 .. 2 dim - 1), or a line segment
     * 'segment(x0, y0, x1, y1)' anywhere in the domain (the paper's pile-like heat source).
     * A segment selects the nodes within half the smallest cell size of it. 'where(EXPRESSION)'
     * selects the nodes at which a muparser expression of x, y (and z) is positive, e.g.
     * 'where(y >= 9)': the nodes at and above a free surface, which its points reach as the
     * ground heaves. Both carry values (temperature, velocity, pore pressure), not fluxes or
     * tractions, which live on faces.
     */
    template <int dim>
    struct BoundaryRegion
    {
      bool                                   is_segment  = false;
      unsigned int                           boundary_id = 0;
      dealii::Point<dim>                     a, b;
      std::shared_ptr<const Expression<dim>> selector; ///< set for 'where(EXPRESSION)'
      std::string                            text;

      /// Whether the region is a face of the grid (not a segment or a 'where' node set).
      bool
      on_face() const
      {
        return !is_segment && !selector;
      }

      /// Parses a region; @p entry names the parameter for messages.
      static BoundaryRegion
      parse(const std::string &text, const std::string &entry, bool allow_segment);

      /// Whether the node at @p x belongs to the region of @p grid (@p h_min: smallest cell size).
      bool
      contains(const dealii::Point<dim> &x, const BackgroundGrid<dim> &grid, double h_min) const;
    };


    /// A scalar value on a region: 'REGION: EXPRESSION'.
    template <int dim>
    struct ScalarCondition
    {
      BoundaryRegion<dim>              region;
      std::shared_ptr<Expression<dim>> value;
    };

    /// One component of a vector on a region: 'REGION: x = EXPRESSION, y = EXPRESSION'.
    template <int dim>
    struct ComponentCondition
    {
      BoundaryRegion<dim>              region;
      unsigned int                     component = 0;
      std::shared_ptr<Expression<dim>> value;
    };

    /// A vector on a face: 'REGION: EXPRESSION_x, EXPRESSION_y'.
    template <int dim>
    struct VectorCondition
    {
      BoundaryRegion<dim>                           region;
      std::vector<std::shared_ptr<Expression<dim>>> value;
    };

    /// Parses 'REGION: EXPRESSION; ...'.
    template <int dim>
    std::vector<ScalarCondition<dim>>
    parse_scalar_conditions(const std::string &text, const std::string &entry, bool allow_segment);

    /// Parses 'REGION: x = EXPRESSION, y = EXPRESSION; ...'.
    template <int dim>
    std::vector<ComponentCondition<dim>>
    parse_component_conditions(const std::string &text, const std::string &entry);

    /// Parses 'REGION: EXPRESSION_x, EXPRESSION_y; ...' (faces only).
    template <int dim>
    std::vector<VectorCondition<dim>>
    parse_vector_conditions(const std::string &text, const std::string &entry);

    /// Smallest cell extent of the grid (collective).
    template <int dim>
    double
    smallest_cell_size(const BackgroundGrid<dim> &grid);
  } // namespace mpm
} // namespace frost
