#pragma once

#include <frost/mpm/grid_parameters.h>

#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/lac/affine_constraints.h>

#include <functional>
#include <list>

namespace frost
{
  namespace mpm
  {
    /**
     * The background grid of the MPM: a p4est-distributed box mesh, the FE_Q(1) DoFHandler that
     * numbers its nodes, and the hanging-node constraints every grid operation goes through, so
     * that adaptively refined grids work without special cases.
     */
    /**
     * The grid's mesh_changed signal: the functions connected to it are called, in the order of
     * connection, each time the mesh changed. A Connection ends its subscription when it is
     * destroyed; the grid must outlive it. Frost's own, not boost::signals2: its template weight
     * in every file that connects changed the compiler's inlining of the hot transfer loops.
     */
    class MeshChangedSignal
    {
    public:
      class Connection
      {
      public:
        Connection()                   = default;
        Connection(const Connection &) = delete;
        Connection &
        operator=(const Connection &) = delete;
        Connection(Connection &&other) noexcept;
        Connection &
        operator=(Connection &&other) noexcept;
        ~Connection();

        /// Ends the subscription (nothing if there is none).
        void
        disconnect();

      private:
        friend class MeshChangedSignal;
        const MeshChangedSignal                   *signal = nullptr;
        std::list<std::function<void()>>::iterator slot;
      };

      /// Subscribes @p f; it is called until the returned Connection is destroyed.
      Connection
      connect(std::function<void()> f) const;

      /// Calls every connected function.
      void
      operator()() const;

    private:
      mutable std::list<std::function<void()>> slots;
    };


    template <int dim>
    class BackgroundGrid
    {
    public:
      explicit BackgroundGrid(MPI_Comm comm);

      /**
       * Builds the mesh of @p parameters and distributes the nodal degrees of freedom. With
       * @p forest (a file written by the triangulation's save(), e.g. in a checkpoint), the
       * refinement is that of the saved forest instead of 'Global refinements'; cell data saved
       * with it (the points) waits for its owner to unpack it.
       */
      void
      create(const GridParameters<dim> &parameters, const std::string &forest = "");

      /**
       * Replaces the mesh by the forest saved in @p forest (see create()). deal.II numbers the
       * cells of a loaded forest afresh, while a forest adapted step by step keeps the numbering
       * of its history: a run that continues from the forest it saved iterates its cells, nodes
       * and points in the order a restart from that forest does. Material points must be removed
       * first; mesh_changed is not emitted (the caller puts the points back, then calls
       * on_mesh_changed()).
       */
      void
      reload(const GridParameters<dim> &parameters, const std::string &forest);

      /**
       * The one path after the mesh changed (refinement, coarsening, repartitioning) or its nodes
       * were renumbered: numbers the nodes (unless @p distribute_dofs is false: the caller has
       * renumbered them), rebuilds the index sets and constraints, then emits mesh_changed, to
       * which everything that caches data of the grid is connected: the particle-grid weights,
       * the heat step (fixed-temperature nodes, smallest cell), the hydro-mechanics (boundary
       * node lists, drained-node pressures, smallest cell) and its pressure equation (pattern,
       * AMG hierarchy, the gathered numbering). Material points must already lie in the cells
       * of the new mesh.
       */
      void
      on_mesh_changed(bool distribute_dofs = true);

      /// Emitted by on_mesh_changed() once the nodes, index sets and constraints are new.
      MeshChangedSignal mesh_changed;

      /// Number of mesh changes so far (on_mesh_changed calls).
      unsigned int n_mesh_changes = 0;

      MPI_Comm                                          comm;
      dealii::parallel::distributed::Triangulation<dim> triangulation;
      dealii::FE_Q<dim>                                 fe;
      dealii::MappingQ1<dim>                            mapping;
      dealii::DoFHandler<dim>                           dof_handler;
      dealii::AffineConstraints<double>                 constraints;
      dealii::IndexSet                                  locally_owned_dofs;
      dealii::IndexSet                                  locally_relevant_dofs;

    private:
      /// Numbers the nodes and builds the index sets and constraints.
      void
      setup_dofs();

      void
      build_index_sets_and_constraints();

    public:
      /// Corners of the box the grid covers (boundary ids 0 .. 2 dim - 1 are its faces).
      dealii::Point<dim> lower, upper;
      /// Particle-to-grid sums exact (ExactSums) and the pressure Poisson equation solved on
      /// rank 0 in a numbering by node position, so that results do not depend on the number of
      /// ranks ('Simulation control/Rank-independent results').
      bool rank_independent = true;
    };
  } // namespace mpm
} // namespace frost
