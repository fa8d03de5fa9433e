#pragma once

#include <frost/mpm/exact_sum.h>
#include <frost/mpm/hydraulic_parameters.h>
#include <frost/mpm/particle_to_grid.h>
#include <frost/mpm/point_data.h>
#include <frost/mpm/shape_functions.h>

#include <deal.II/base/timer.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <cstdint>
#include <memory>
#include <tbb/enumerable_thread_specific.h>
#include <utility>
#include <vector>

namespace frost
{
  namespace mpm
  {
    /// What the pressure Poisson equation needs of one material point (Eq. 32).
    template <int dim>
    struct PressurePointData
    {
      double volume    = 0; ///< V_p
      double diffusion = 0; ///< dt [n_l / rho_l + (n_s + n_c - zeta n_c)(n_s + n_c) / rho_sc]
      double storage   = 0; ///< n_l / (K_l dt)
      double source    = 0; ///< -(1 - zeta n_c) div v_s* - (zeta phi S_l' - beta_m) dT / dt
      dealii::Tensor<1, dim> flux; ///< n_l (v_l* - v_s*)
    };


    /**
     * The pressure Poisson equation for the pressure increment dp = p^{k+1} - p^k (Eq. 17 in the
     * weak form of Eqs. 32-37), assembled on the grid with the material points as quadrature
     * points:
     *
     *   sum_p V_p [D_p grad S_Ip . grad S_Jp + s_p S_Ip S_Jp] dp_J
     *     = sum_p V_p [S_Ip q_p + grad S_Ip . f_p],
     *
     * with D_p the diffusion, s_p the storage, q_p the source and f_p the relative liquid flux of
     * PressurePointData. Nodes that no point touches carry no equation: their increment is 0.
     * Prescribed pore pressures give inhomogeneous constraints, eliminated symmetrically, so the
     * matrix stays symmetric positive definite and CG with Trilinos ML (AMG) applies. The matrix
     * lives on a pattern fixed for the mesh (ParticleGridWeights::add_couplings), and the AMG
     * hierarchy is kept while the set of constrained nodes does not change.
     *
     * With BackgroundGrid::rank_independent the point terms are summed exactly (ExactSums), the
     * assembled rows are gathered on rank 0, which eliminates the constraints and solves in a
     * numbering of the nodes by position, and broadcasts the increments: the same system and the
     * same arithmetic on any number of ranks. Otherwise the system is solved distributed.
     */
    template <int dim>
    class PressurePoisson
    {
    public:
      PressurePoisson(const BackgroundGrid<dim> &grid, const HydraulicParameters<dim> &parameters);

      /// Builds the matrix pattern; call after the mesh changed.
      void
      reinit(const ParticleGridWeights<dim> &weights);

      /**
       * Assembles and solves. @p nodal_mass (ghosted) tells which nodes carry material;
       * @p prescribed lists (locally relevant node, increment) pairs. @p dp is the ghosted result.
       */
      void
      solve(const ParticleGridWeights<dim>                                        &weights,
            const PointData<PressurePointData<dim>>                               &points,
            const NodalVector                                                     &nodal_mass,
            const std::vector<std::pair<dealii::types::global_dof_index, double>> &prescribed,
            NodalVector                                                           &dp,
            dealii::TimerOutput                                                   &timer);

      /// After the mesh changed: the next solve builds the pattern, the gathered numbering and the
      /// AMG hierarchy afresh.
      void
      on_mesh_changed()
      {
        pattern_ready        = false;
        constraint_signature = 0;
        amg.reset();
      }

      /// Drops the AMG hierarchy: the next solve builds it afresh. A checkpoint does this, so that
      /// a restarted run and the uninterrupted one precondition alike (bitwise continuation).
      void
      reset_preconditioner()
      {
        amg.reset();
      }

      unsigned int total_iterations = 0; ///< CG iterations of all solves
      unsigned int n_solves         = 0;
      unsigned int n_amg_setups     = 0;

    private:
      /// Rank 0's numbering of the nodes by position and the pattern of the gathered system.
      void
      reinit_gathered();

      /// Gathers the assembled system on rank 0, solves it there and broadcasts the increments
      /// into #solution. @p fixed_value is NaN on free owned nodes.
      void
      solve_gathered(const std::vector<double> &fixed_value, std::uint64_t signature);

      /**
       * Exact sums: the point terms added on all threads into per-thread copies of the pattern's
       * rows of the locally relevant nodes (#local_row_start, #local_column), then to the matrix
       * and the right-hand side a row at a time. The sums being exact, the system is bitwise
       * the one of adding each point's cell matrix to the matrix, on any number of threads.
       */
      void
      assemble_exactly(const ParticleGridWeights<dim>          &weights,
                       const PointData<PressurePointData<dim>> &points);

      /// CG with the AMG of @p system (rebuilt if needed) on @p A x = b; returns the iterations.
      template <class Matrix, class Vector>
      unsigned int
      solve_with_amg(const Matrix &A, Vector &x, const Vector &b, std::uint64_t signature);

      const BackgroundGrid<dim>                                 &grid;
      const HydraulicParameters<dim>                            &parameters;
      dealii::TrilinosWrappers::SparseMatrix                     matrix;
      dealii::TrilinosWrappers::MPI::Vector                      rhs, solution;
      std::unique_ptr<dealii::TrilinosWrappers::PreconditionAMG> amg;
      std::uint64_t                                              constraint_signature = 0;
      bool                                                       pattern_ready        = false;
      ExactSums                                                  sums;

      // The pattern's rows of the locally relevant nodes, in the order of
      // ParticleGridWeights::relevant_nodes, with sorted columns (assemble_exactly).
      std::vector<unsigned int>                    local_row_start;
      std::vector<dealii::types::global_dof_index> local_column;
      /// Per locally owned cell c with patch size P (ParticleGridWeights::patch): the position in
      /// #local_column of the entry (row of slot i, column of slot j) is
      /// entry_table[table_start[c] + P * i + j]. Built with the pattern, once per mesh.
      std::vector<unsigned int> table_start, entry_table;
      struct AssemblySink
      {
        ExactSums           sums;
        std::vector<double> matrix, rhs;
        std::uint64_t       pass = 0;
      };
      tbb::enumerable_thread_specific<AssemblySink> assembly_sinks;
      std::uint64_t                                 assembly_pass = 0;
      std::vector<double>                           total_matrix, total_rhs;

      // The gathered system on rank 0: node k of the position numbering is global node
      // by_position[k]; entry e of the rows rank r sends lands at CSR position
      // gathered_position[offset[r] + e].
      std::vector<dealii::types::global_dof_index> by_position;
      std::vector<unsigned int>                    position_of; ///< global node -> position
      std::vector<unsigned int>                    row_start, diagonal, gathered_position;
      std::vector<unsigned int>                    gathered_row, gathered_length;
      std::vector<dealii::types::global_dof_index> column;
      std::vector<int>                             counts, offsets;
      std::vector<double> value, send, received, broadcast, gathered_rhs, gathered_fixed;
      dealii::TrilinosWrappers::SparseMatrix serial_matrix;
      dealii::TrilinosWrappers::MPI::Vector  serial_rhs, serial_solution;
    };
  } // namespace mpm
} // namespace frost
