#pragma once

#include <frost/mpm/grid_parameters.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>

namespace frost
{
  namespace mpm
  {
    /**
     * The background grid of the MPM: a p4est-distributed box mesh, the FE_Q(1) DoFHandler that
     * numbers its nodes, and the hanging-node constraints every grid operation goes through, so
     * that adaptively refined grids work without special cases.
     */
    template <int dim>
    class BackgroundGrid
    {
    public:
      explicit BackgroundGrid(MPI_Comm comm);

      /// Builds the mesh of @p parameters and distributes the nodal degrees of freedom.
      void
      create(const GridParameters<dim> &parameters);

      /// Renumbers nodes and rebuilds constraints after the mesh changed.
      void
      setup_dofs();

      MPI_Comm                                          comm;
      dealii::parallel::distributed::Triangulation<dim> triangulation;
      dealii::FE_Q<dim>                                 fe;
      dealii::MappingQ1<dim>                            mapping;
      dealii::DoFHandler<dim>                           dof_handler;
      dealii::AffineConstraints<double>                 constraints;
      dealii::IndexSet                                  locally_owned_dofs;
      dealii::IndexSet                                  locally_relevant_dofs;
      /// Corners of the box the grid covers (boundary ids 0 .. 2 dim - 1 are its faces).
      dealii::Point<dim> lower, upper;
      /// Particle-to-grid sums exact (ExactSums) and the pressure Poisson equation solved on
      /// rank 0 in a numbering by node position, so that results do not depend on the number of
      /// ranks ('Simulation control/Rank-independent results').
      bool rank_independent = true;
    };
  } // namespace mpm
} // namespace frost
