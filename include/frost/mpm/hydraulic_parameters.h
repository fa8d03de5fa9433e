#pragma once

#include <frost/mpm/boundary_conditions.h>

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
     * Subsection "Hydraulics": Darcy flow of the pore liquid (Eqs. 2, 5, 16, 17 and 19), its
     * boundary conditions (Eqs. 8, 9 and 12) and the solver of the pressure Poisson equation.
     */
    template <int dim>
    struct HydraulicParameters
    {
      bool                                 enabled = false;
      std::vector<ScalarCondition<dim>>    pore_pressure;
      std::vector<ComponentCondition<dim>> liquid_velocity;
      std::vector<VectorCondition<dim>>    liquid_traction;
      double                               tolerance      = 1e-10;
      unsigned int                         max_iterations = 1000;
      bool                                 reuse_amg      = true;
      /// Grid-to-point transfer of the pore pressure: APIC (the points carry grad p and take the
      /// grid field) or FLIP (the points add the increments).
      bool apic = true;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace mpm
} // namespace frost
