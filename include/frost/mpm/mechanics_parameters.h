#pragma once

#include <frost/mpm/boundary_conditions.h>

#include <deal.II/base/tensor.h>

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
     * Subsection "Mechanics": the momentum balance of the mixture (Eqs. 4, 15 and 18), its body
     * force and its boundary conditions (Eqs. 8 and 11).
     */
    template <int dim>
    struct MechanicsParameters
    {
      bool                                 enabled = false;
      dealii::Tensor<1, dim>               gravity;
      std::vector<ComponentCondition<dim>> solid_velocity;
      std::vector<VectorCondition<dim>>    traction;
      /// Blend of the grid-to-point velocity transfer: 1 FLIP, 0 PIC.
      double flip_fraction       = 1.0;
      bool   allow_unstable_step = false;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace mpm
} // namespace frost
