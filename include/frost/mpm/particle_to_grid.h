#pragma once

#include <frost/mpm/background_grid.h>
#include <frost/mpm/material_points.h>

#include <deal.II/lac/la_parallel_vector.h>

namespace frost
{
  namespace mpm
  {
    using NodalVector = dealii::LinearAlgebra::distributed::Vector<double>;

    /**
     * Particle-to-grid transfer of mixture mass (solid + liquid) and temperature with the nodal
     * shape functions of the grid (standard MPM weights): m_I = sum_p N_I(x_p) m_p and T_I = sum_p
     * N_I(x_p) m_p T_p / m_I. Hanging nodes are condensed through the grid's constraints, which
     * keeps the total mass exact. Nodes without material get m_I = 0, T_I = 0.
     */
    template <int dim>
    void
    transfer_mass_and_temperature(const BackgroundGrid<dim> &grid,
                                  const MaterialPoints<dim> &points,
                                  NodalVector               &nodal_mass,
                                  NodalVector               &nodal_temperature);
  } // namespace mpm
} // namespace frost
