#include <frost/mpm/cell_loop.h>
#include <frost/mpm/exact_sum.h>
#include <frost/mpm/particle_to_grid.h>

#include <vector>

namespace frost
{
  namespace mpm
  {
    template <int dim>
    void
    transfer_mass_and_temperature(const BackgroundGrid<dim> &grid,
                                  const MaterialPoints<dim> &points,
                                  NodalVector               &nodal_mass,
                                  NodalVector               &nodal_temperature)
    {
      using Layout = PropertyLayout<dim>;
      nodal_mass.reinit(grid.locally_owned_dofs, grid.locally_relevant_dofs, grid.comm);
      nodal_temperature.reinit(nodal_mass);

      const unsigned int                           n_dofs = grid.fe.n_dofs_per_cell();
      std::vector<dealii::types::global_dof_index> dofs(n_dofs);
      dealii::Vector<double>                       cell_mass(n_dofs), cell_mt(n_dofs);

      // A fresh ExactSums guesses no quantum: the first pass only finds it (output, not the step).
      ExactSums  sums(2, grid.rank_independent);
      const auto transfer_pass = [&]()
      {
        nodal_mass        = 0;
        nodal_temperature = 0;
        for_each_cell_with_points(
            grid,
            points,
            [&](const auto &cell, auto &range)
            {
              cell->get_dof_indices(dofs);
              // Point by point: each point's terms are what ExactSums rounds.
              for (const auto &p : range)
              {
                const auto   props = p.get_properties();
                const double m     = props[Layout::solid_mass] + props[Layout::liquid_mass];
                const double T     = props[Layout::temperature];
                const auto   xi    = p.get_reference_location();
                for (unsigned int i = 0; i < n_dofs; ++i)
                {
                  const double N = grid.fe.shape_value(i, xi);
                  cell_mass(i)   = N * m;
                  cell_mt(i)     = N * m * T;
                }
                add_exactly(grid.constraints, dofs, cell_mass, nodal_mass, sums, 0);
                add_exactly(grid.constraints, dofs, cell_mt, nodal_temperature, sums, 1);
              }
            });
        nodal_mass.compress(dealii::VectorOperation::add);
        nodal_temperature.compress(dealii::VectorOperation::add);
      };
      sums.sum(grid.comm, transfer_pass);

      for (const auto i : grid.locally_owned_dofs)
        nodal_temperature[i] = nodal_mass[i] > 0 ? nodal_temperature[i] / nodal_mass[i] : 0.0;
      grid.constraints.distribute(nodal_temperature);
      nodal_mass.update_ghost_values();
      nodal_temperature.update_ghost_values();
    }

    template void
    transfer_mass_and_temperature<2>(const BackgroundGrid<2> &,
                                     const MaterialPoints<2> &,
                                     NodalVector &,
                                     NodalVector &);
  } // namespace mpm
} // namespace frost
