#pragma once

#include <deal.II/base/point.h>

namespace frost
{
  namespace mpm
  {
    /**
     * Orders positions by their last coordinate, then the ones before (y, then x in 2D). Sums
     * taken in this order do not depend on how cells, nodes or points are numbered, which differs
     * between partitions of an adapted forest.
     */
    template <int dim>
    inline bool
    position_less(const dealii::Point<dim> &a, const dealii::Point<dim> &b)
    {
      for (unsigned int d = dim; d-- > 0;)
        if (a[d] != b[d])
          return a[d] < b[d];
      return false;
    }
  } // namespace mpm
} // namespace frost
