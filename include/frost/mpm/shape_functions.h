#pragma once

#include <frost/mpm/background_grid.h>
#include <frost/mpm/material_points.h>
#include <frost/mpm/point_data.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <vector>

namespace frost
{
  namespace mpm
  {
    /// How a material point sees the grid: standard MPM (the shape functions at the point) or
    /// GIMP (their average over the point's domain, Eq. 21).
    enum class ShapeFunctionType
    {
      standard,
      gimp
    };


    /**
     * The weights S_Ip and gradients grad S_Ip of every local material point for every node it
     * touches, computed once per step and used by every transfer of that step.
     *
     * GIMP (Eq. 21): the point's domain is the axis-parallel box x_p +- l_p (l_p the property
     * domain_half_length, stretched with the deformation). Its overlap with each cell of the
     * point's cell and of the cells that share a vertex with it is a box on which the bilinear
     * shape functions integrate in closed form, so S_Ip and grad S_Ip are exact. The part of the
     * domain outside the grid is dropped and the weights are divided by the volume that remains, so
     * that sum_I S_Ip = 1 and sum_I grad S_Ip = 0 hold for every point, at the boundary too.
     * Standard MPM is the limit l_p -> 0.
     *
     * Hanging nodes are folded in: a constrained node's weight goes to its masters with the
     * constraint's coefficients, so that the stored entries refer to unconstrained nodes only and a
     * transfer is a plain sum. Entries of one point have distinct nodes.
     *
     * Computing the weights numbers the points (PointNumbering): point p is the p-th particle of
     * the handler at that time. The per-point arrays of the step (PointData) and its loops
     * (for_each_point) use that numbering; compute() again after points moved to other cells.
     */
    template <int dim>
    class ParticleGridWeights : public PointNumbering
    {
    public:
      explicit ParticleGridWeights(const BackgroundGrid<dim> &grid);

      /// Connected to the grid's mesh_changed signal with its address: neither copied nor moved.
      ParticleGridWeights(const ParticleGridWeights &) = delete;
      ParticleGridWeights &
      operator=(const ParticleGridWeights &) = delete;

      /// Rebuilds the per-cell data after the mesh or its DoFs changed (connected to the grid's
      /// mesh_changed signal).
      void
      reinit();

      /// Computes the weights of all local points.
      void
      compute(const MaterialPoints<dim> &points, ShapeFunctionType type);

      /**
       * Adds to @p pattern (rows: locally relevant nodes) the couplings that point-quadrature
       * matrices of these weights can have: all pairs of nodes of a cell and the cells that share
       * a vertex with it (hanging nodes through their masters). A superset, fixed for a mesh, so
       * that a matrix on it keeps its pattern while points move.
       */
      void
      add_couplings(dealii::DynamicSparsityPattern &pattern) const;

      /**
       * Adds to @p out the (node, N_I(x)) pairs of the standard shape functions at @p x, which
       * must lie in the cell of point @p p or a cell that shares a vertex with it (a point
       * slightly outside the grid is moved onto it). Used for the tractions on the faces of the
       * points' domains.
       */
      void
      shape_values_at(unsigned int                                                     p,
                      const dealii::Point<dim>                                        &x,
                      std::vector<std::pair<dealii::types::global_dof_index, double>> &out) const;

      /**
       * The nodes that points in the locally owned cell @p c can reach (those of the cell and of
       * the cells that share a vertex with it, hanging nodes replaced by their masters), as
       * indices among the locally relevant nodes. Entry e of a point in cell c has node
       * relevant_nodes[patch(c)[slot[e]]]. A node outside the locally relevant ones (a master
       * beyond a ghost neighbour, which no point of the cell reaches) is
       * numbers::invalid_unsigned_int.
       */
      const std::vector<unsigned int> &
      patch(const unsigned int c) const
      {
        return cells[c].patch_local;
      }

      /// Position of the locally relevant node @p i.
      const dealii::Point<dim> &
      position(const dealii::types::global_dof_index i) const
      {
        return node_position[relevant.index_within_set(i)];
      }

      /// Entries of point @p p are begin(p) .. end(p) - 1.
      unsigned int
      begin(const unsigned int p) const
      {
        return offsets[p];
      }
      unsigned int
      end(const unsigned int p) const
      {
        return offsets[p + 1];
      }

      std::vector<unsigned int>                    offsets;
      std::vector<dealii::types::global_dof_index> node;      ///< global node (DoF) index
      std::vector<double>                          value;     ///< S_Ip
      std::vector<dealii::Tensor<1, dim>>          gradient;  ///< grad S_Ip
      std::vector<dealii::Tensor<1, dim>>          offset;    ///< x_I - x_p (APIC)
      std::vector<unsigned int>                    home_cell; ///< active cell index of each point
      /// Index of each entry's node among the locally relevant nodes (relevant_nodes), for
      /// sums into per-thread arrays (NodalScatter).
      std::vector<unsigned int> local_node;
      /// Index of each entry's node in the patch of its point's cell (patch()), for assembly
      /// into a matrix through a table per cell instead of a search per entry.
      std::vector<unsigned short> slot;
      /// The locally relevant nodes in increasing order: relevant_nodes[local_node[e]] == node[e].
      std::vector<dealii::types::global_dof_index> relevant_nodes;
      /// The particle of each point: random access for loops over the points on threads
      /// (PointAccess); a particle iterator alone steps one point at a time.
      std::vector<typename dealii::Particles::ParticleHandler<dim>::particle_iterator>
          point_iterators;

    private:
      struct CellData
      {
        dealii::Point<dim>                           lower;
        dealii::Tensor<1, dim>                       extent;
        std::vector<dealii::types::global_dof_index> dofs;
        std::vector<unsigned int>                    neighbors; ///< active cell indices
        bool                                         valid = false;
        /// Locally owned cells only: the nodes its points reach, in the order in which they
        /// first occur over the cell's vertices and then its neighbours' (global and relevant
        /// indices; patch()), and each vertex of the cell (q = 0) and of its neighbours (q = 1,
        /// 2, ...) resolved to the patch: vertex v of q is vertices[n * q + v] (n vertices per
        /// cell). Built once per mesh, so that the per-point loop neither looks constraints up
        /// nor searches its entries.
        std::vector<dealii::types::global_dof_index> patch;
        std::vector<unsigned int>                    patch_local;
        struct Vertex
        {
          unsigned int   first_master = 0; ///< into masters, for a hanging node
          unsigned short n_masters    = 0; ///< 0: not a hanging node, its own node is slot
          unsigned short slot         = 0;
        };
        /// A master of a hanging node: its constraint coefficient and its slot in the patch.
        struct Master
        {
          double         weight;
          unsigned short slot;
        };
        std::vector<Vertex> vertices;
        std::vector<Master> masters;
      };

      /// The entries of one point while they are added up.
      struct Scratch
      {
        std::vector<unsigned short>         slot;          ///< patch slot of each entry
        std::vector<int>                    entry_of_slot; ///< -1 where no entry yet
        std::vector<double>                 value;
        std::vector<dealii::Tensor<1, dim>> gradient;
        double                              volume = 0;
        /// Whether a hanging node passed its weight on to its masters: the entries are then in
        /// the order of the masters' DoF indices, which depends on the partition.
        bool                      constrained = false;
        std::vector<unsigned int> order; ///< the entries sorted by node position
      };

      /// The entries of a block of consecutive points, computed on one thread.
      struct Block
      {
        std::vector<unsigned int>                    n_entries; ///< per point of the block
        std::vector<dealii::types::global_dof_index> node;
        std::vector<double>                          value;
        std::vector<dealii::Tensor<1, dim>>          gradient, offset;
        std::vector<unsigned int>                    local_node;
        std::vector<unsigned short>                  slot;
        Scratch                                      scratch;
      };

      /// Resolves the vertices of a locally owned cell and its neighbours to its patch.
      void
      build_patch(CellData &data) const;

      /// Adds the contributions of the box [a, b] clipped to @p cell, overlap cell @p q of
      /// @p home's patch, into @p scratch.
      void
      add_overlap(const CellData           &home,
                  unsigned int              q,
                  const CellData           &cell,
                  const dealii::Point<dim> &x_p,
                  const dealii::Point<dim> &a,
                  const dealii::Point<dim> &b,
                  bool                      point_only,
                  Scratch                  &scratch) const;

      /// Computes the entries of the points @p begin .. @p end - 1 into @p block.
      void
      compute_block(unsigned int      begin,
                    unsigned int      end,
                    ShapeFunctionType type,
                    Block            &block) const;

      const BackgroundGrid<dim>      &grid;
      MeshChangedSignal::Connection   mesh_connection;
      std::vector<CellData>           cells;
      std::vector<dealii::Point<dim>> node_position; ///< by local index of relevant DoFs
      dealii::IndexSet                relevant;
      /// One per block of points_per_task points, kept between steps (no allocation once sized).
      std::vector<Block> blocks;
    };
  } // namespace mpm
} // namespace frost
