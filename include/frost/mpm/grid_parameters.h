#pragma once

#include <frost/mpm/adaptive_refinement_parameters.h>

#include <deal.II/base/point.h>

#include <array>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  namespace mpm
  {
    /**
     * Subsection "Grid": the rectangular (box) background grid. Boundary ids follow deal.II's
     * colorized hyper_rectangle: 0 left (x = x_min), 1 right, 2 bottom, 3 top (, 4 front, 5 back).
     */
    template <int dim>
    struct GridParameters
    {
      dealii::Point<dim>            lower;
      dealii::Point<dim>            upper;
      std::array<unsigned int, dim> cells{};
      unsigned int                  global_refinements = 0;
      bool                          rank_independent   = true;
      /// Subsection "Grid/Adaptive refinement".
      AdaptiveRefinementParameters adaptive;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace mpm
} // namespace frost
