#include <frost/mpm/pressure_poisson.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/vector.h>

namespace frost
{
  namespace mpm
  {
    template <int dim>
    PressurePoisson<dim>::PressurePoisson(const BackgroundGrid<dim>      &grid,
                                          const HydraulicParameters<dim> &parameters)
        : grid(grid)
        , parameters(parameters)
    {
    }


    template <int dim>
    void
    PressurePoisson<dim>::reinit(const ParticleGridWeights<dim> &weights)
    {
      dealii::DynamicSparsityPattern pattern(grid.locally_relevant_dofs);
      weights.add_couplings(pattern);
      dealii::SparsityTools::distribute_sparsity_pattern(pattern,
                                                         grid.locally_owned_dofs,
                                                         grid.comm,
                                                         grid.locally_relevant_dofs);
      matrix.reinit(grid.locally_owned_dofs, grid.locally_owned_dofs, pattern, grid.comm);
      rhs.reinit(grid.locally_owned_dofs, grid.comm);
      solution.reinit(grid.locally_owned_dofs, grid.comm);
      amg.reset();
      pattern_ready = true;
    }


    template <int dim>
    void
    PressurePoisson<dim>::solve(
        const ParticleGridWeights<dim>                                        &weights,
        const std::vector<PressurePointData<dim>>                             &points,
        const NodalVector                                                     &nodal_mass,
        const std::vector<std::pair<dealii::types::global_dof_index, double>> &prescribed,
        NodalVector                                                           &dp,
        dealii::TimerOutput                                                   &timer)
    {
      if (!pattern_ready)
        reinit(weights);
      AssertDimension(points.size(), weights.n_points());

      dealii::AffineConstraints<double> constraints;
      std::uint64_t                     signature = 0;
      {
        dealii::TimerOutput::Scope t(timer, "PPE assembly");
        // Nodes without material have no equation; prescribed pressures are inhomogeneous.
        constraints.reinit(grid.locally_relevant_dofs);
        for (const auto &[i, value] : prescribed)
        {
          constraints.add_line(i);
          constraints.set_inhomogeneity(i, value);
        }
        for (const auto i : grid.locally_relevant_dofs)
          if (!(nodal_mass[i] > 0) && !constraints.is_constrained(i))
            constraints.add_line(i);
        constraints.close();
        for (const auto i : grid.locally_owned_dofs)
          if (constraints.is_constrained(i))
            signature += (i + 1) * 0x9E3779B97F4A7C15ull ^ (nodal_mass[i] > 0 ? 1 : 2);
        signature = dealii::Utilities::MPI::sum(signature, grid.comm);

        matrix = 0;
        rhs    = 0;
        dealii::FullMatrix<double>                   local_matrix;
        dealii::Vector<double>                       local_rhs;
        std::vector<dealii::types::global_dof_index> dofs;
        for (unsigned int p = 0; p < points.size(); ++p)
        {
          const unsigned int b = weights.begin(p), n = weights.end(p) - b;
          const auto        &data = points[p];
          local_matrix.reinit(n, n);
          local_rhs.reinit(n);
          dofs.assign(weights.node.begin() + b, weights.node.begin() + b + n);
          for (unsigned int i = 0; i < n; ++i)
          {
            const double                  S_i = weights.value[b + i];
            const dealii::Tensor<1, dim> &G_i = weights.gradient[b + i];
            for (unsigned int j = 0; j < n; ++j)
              local_matrix(i, j) = data.volume * (data.diffusion * (G_i * weights.gradient[b + j]) +
                                                  data.storage * S_i * weights.value[b + j]);
            local_rhs(i) = data.volume * (S_i * data.source + G_i * data.flux);
          }
          constraints.distribute_local_to_global(local_matrix, local_rhs, dofs, matrix, rhs);
        }
        matrix.compress(dealii::VectorOperation::add);
        rhs.compress(dealii::VectorOperation::add);
        // Rows that no point reached: identity, so that the system stays regular.
        for (const auto i : grid.locally_owned_dofs)
          if (constraints.is_constrained(i) && matrix.diag_element(i) == 0)
          {
            matrix.set(i, i, 1.0);
          }
        matrix.compress(dealii::VectorOperation::insert);
      }

      if (!amg || !parameters.reuse_amg || signature != constraint_signature)
      {
        dealii::TimerOutput::Scope                                t(timer, "AMG set-up");
        dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
        data.elliptic              = true;
        data.higher_order_elements = false;
        data.smoother_sweeps       = 2;
        data.aggregation_threshold = 0.02;
        amg                        = std::make_unique<dealii::TrilinosWrappers::PreconditionAMG>();
        amg->initialize(matrix, data);
        constraint_signature = signature;
        ++n_amg_setups;
      }

      {
        dealii::TimerOutput::Scope t(timer, "PPE solve");
        solution          = 0;
        const double norm = rhs.l2_norm();
        if (norm > 0)
        {
          dealii::SolverControl control(parameters.max_iterations, parameters.tolerance * norm);
          dealii::SolverCG<dealii::TrilinosWrappers::MPI::Vector> cg(control);
          try
          {
            cg.solve(matrix, solution, rhs, *amg);
          }
          catch (const dealii::SolverControl::NoConvergence &e)
          {
            AssertThrow(
                false,
                dealii::ExcMessage("The pressure Poisson equation did not converge in " +
                                   std::to_string(e.last_step) + " CG iterations (residual " +
                                   std::to_string(e.last_residual) + " against " +
                                   std::to_string(parameters.tolerance * norm) +
                                   "). Raise 'Hydraulics/Maximum iterations' or the tolerance."));
          }
          total_iterations += control.last_step();
        }
        constraints.distribute(solution);
        ++n_solves;
        dp.reinit(grid.locally_owned_dofs, grid.locally_relevant_dofs, grid.comm);
        for (const auto i : grid.locally_owned_dofs)
          dp[i] = solution[i];
        dp.update_ghost_values();
      }
    }

    template class PressurePoisson<2>;
  } // namespace mpm
} // namespace frost
