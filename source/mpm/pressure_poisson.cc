#include <frost/mpm/point_loops.h>
#include <frost/mpm/pressure_poisson.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_index_access.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace frost
{
  namespace mpm
  {
    namespace
    {
      /// A CG solve that did not converge, carried to every rank before it becomes an error.
      struct NoConvergence
      {
        unsigned int last_step;
        double       last_residual, limit;
      };
    } // namespace


    template <int dim>
    PressurePoisson<dim>::PressurePoisson(const BackgroundGrid<dim>      &grid,
                                          const HydraulicParameters<dim> &parameters)
        : grid(grid)
        , parameters(parameters)
        , sums(2, grid.rank_independent)
    {
    }


    template <int dim>
    void
    PressurePoisson<dim>::reinit(const ParticleGridWeights<dim> &weights)
    {
      dealii::DynamicSparsityPattern pattern(grid.locally_relevant_dofs);
      weights.add_couplings(pattern);
      // The rows of the relevant nodes as this rank's points fill them, before the pattern is
      // distributed to the rows' owners.
      local_row_start.assign(1, 0);
      local_column.clear();
      for (const auto i : weights.relevant_nodes)
      {
        for (auto entry = pattern.begin(i); entry != pattern.end(i); ++entry)
          local_column.push_back(entry->column());
        local_row_start.push_back(local_column.size());
      }
      // Each cell's table of positions for the exact assembly, searched once here instead of
      // at every entry of every point in every assembly. Nodes outside the relevant ones (no
      // point reaches them) get no position.
      const unsigned int n_cells = grid.triangulation.n_active_cells();
      table_start.assign(n_cells + 1, 0);
      entry_table.clear();
      if (grid.rank_independent)
        for (unsigned int c = 0; c < n_cells; ++c)
        {
          const auto &patch = weights.patch(c);
          for (const unsigned int row : patch)
          {
            for (const unsigned int column : patch)
            {
              constexpr unsigned int none = dealii::numbers::invalid_unsigned_int;
              if (row == none || column == none)
              {
                entry_table.push_back(none);
                continue;
              }
              const auto *first = local_column.data() + local_row_start[row];
              const auto *last  = local_column.data() + local_row_start[row + 1];
              const auto *entry = std::lower_bound(first, last, weights.relevant_nodes[column]);
              AssertThrow(entry != last && *entry == weights.relevant_nodes[column],
                          dealii::ExcInternalError());
              entry_table.push_back(entry - local_column.data());
            }
          }
          table_start[c + 1] = entry_table.size();
        }
      dealii::SparsityTools::distribute_sparsity_pattern(pattern,
                                                         grid.locally_owned_dofs,
                                                         grid.comm,
                                                         grid.locally_relevant_dofs);
      matrix.reinit(grid.locally_owned_dofs, grid.locally_owned_dofs, pattern, grid.comm);
      rhs.reinit(grid.locally_owned_dofs, grid.comm);
      solution.reinit(grid.locally_owned_dofs, grid.comm);
      amg.reset();
      pattern_ready = true;
      if (grid.rank_independent)
        reinit_gathered();
    }


    template <int dim>
    void
    PressurePoisson<dim>::reinit_gathered()
    {
      using dealii::types::global_dof_index;
      const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(grid.comm);

      // The position of every owned node (FE_Q(1): the nodes are the vertices), and the pattern
      // of the owned rows: [row, length, columns...].
      std::vector<double> points;
      {
        std::vector<bool> seen(grid.locally_owned_dofs.n_elements(), false);
        for (const auto &cell : grid.dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            for (const unsigned int v : cell->vertex_indices())
            {
              const global_dof_index i = cell->vertex_dof_index(v, 0);
              if (!grid.locally_owned_dofs.is_element(i))
                continue;
              const auto local = grid.locally_owned_dofs.index_within_set(i);
              if (seen[local])
                continue;
              seen[local] = true;
              points.push_back(static_cast<double>(i));
              for (unsigned int d = 0; d < dim; ++d)
                points.push_back(cell->vertex(v)[d]);
            }
      }
      // Epetra's local rows are the owned nodes in increasing order (as fixed_value has them).
      std::vector<global_dof_index> structure;
      unsigned int                  n_values = 0;
      const Epetra_CrsMatrix       &A        = matrix.trilinos_matrix();
      AssertThrow(A.NumMyRows() == static_cast<int>(grid.locally_owned_dofs.n_elements()),
                  dealii::ExcInternalError());
      for (int row = 0; row < A.NumMyRows(); ++row)
      {
        int     length;
        double *values;
        int    *columns;
        A.ExtractMyRowView(row, length, values, columns);
        AssertThrow(
            static_cast<global_dof_index>(dealii::TrilinosWrappers::global_row_index(A, row)) ==
                grid.locally_owned_dofs.nth_index_in_set(row),
            dealii::ExcInternalError());
        structure.push_back(dealii::TrilinosWrappers::global_row_index(A, row));
        structure.push_back(length);
        for (int e = 0; e < length; ++e)
          structure.push_back(dealii::TrilinosWrappers::global_column_index(A, columns[e]));
        n_values += 2 + length;
      }
      send.resize(n_values);
      const auto all_points    = dealii::Utilities::MPI::gather(grid.comm, points, 0);
      const auto all_structure = dealii::Utilities::MPI::gather(grid.comm, structure, 0);
      const auto all_counts    = dealii::Utilities::MPI::gather(grid.comm, n_values, 0);
      if (rank != 0)
        return;

      const global_dof_index                                       n = grid.dof_handler.n_dofs();
      std::vector<std::pair<dealii::Point<dim>, global_dof_index>> nodes;
      for (const auto &part : all_points)
        for (std::size_t k = 0; k < part.size(); k += dim + 1)
        {
          dealii::Point<dim> x;
          for (unsigned int d = 0; d < dim; ++d)
            x[d] = part[k + 1 + d];
          nodes.emplace_back(x, static_cast<global_dof_index>(part[k]));
        }
      AssertThrow(nodes.size() == n, dealii::ExcInternalError());
      std::sort(nodes.begin(),
                nodes.end(),
                [](const auto &a, const auto &b)
                {
                  for (unsigned int d = 0; d < dim; ++d)
                    if (a.first[d] != b.first[d])
                      return a.first[d] < b.first[d];
                  return a.second < b.second;
                });
      by_position.resize(n);
      position_of.assign(n, 0);
      for (unsigned int k = 0; k < n; ++k)
      {
        by_position[k]               = nodes[k].second;
        position_of[nodes[k].second] = k;
      }

      // The CSR pattern in the position numbering, with sorted columns, and where each gathered
      // entry goes.
      std::vector<std::vector<unsigned int>> rows(n);
      for (const auto &part : all_structure)
        for (std::size_t k = 0; k < part.size();)
        {
          auto &columns = rows[position_of[part[k]]];
          for (global_dof_index e = 0; e < part[k + 1]; ++e)
            columns.push_back(position_of[part[k + 2 + e]]);
          k += 2 + part[k + 1];
        }
      row_start.assign(1, 0);
      column.clear();
      dealii::DynamicSparsityPattern pattern(n, n);
      for (unsigned int r = 0; r < n; ++r)
      {
        auto &columns = rows[r];
        std::sort(columns.begin(), columns.end());
        columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
        if (!std::binary_search(columns.begin(), columns.end(), r))
          columns.insert(std::lower_bound(columns.begin(), columns.end(), r), r);
        column.insert(column.end(), columns.begin(), columns.end());
        row_start.push_back(column.size());
        for (const auto c : columns)
          pattern.add(r, c);
      }
      gathered_position.clear();
      gathered_row.clear();
      gathered_length.clear();
      diagonal.resize(n);
      for (unsigned int r = 0; r < n; ++r)
        diagonal[r] =
            std::lower_bound(column.begin() + row_start[r], column.begin() + row_start[r + 1], r) -
            column.begin();
      for (const auto &part : all_structure)
        for (std::size_t k = 0; k < part.size();)
        {
          const unsigned int r = position_of[part[k]];
          gathered_row.push_back(r);
          gathered_length.push_back(part[k + 1]);
          const auto begin = column.begin() + row_start[r];
          const auto end   = column.begin() + row_start[r + 1];
          for (global_dof_index e = 0; e < part[k + 1]; ++e)
            gathered_position.push_back(std::lower_bound(begin, end, position_of[part[k + 2 + e]]) -
                                        column.begin());
          k += 2 + part[k + 1];
        }
      counts.assign(all_counts.begin(), all_counts.end());
      offsets.assign(1, 0);
      for (const int c : counts)
        offsets.push_back(offsets.back() + c);
      received.resize(offsets.back());
      value.resize(column.size());

      const dealii::IndexSet all = dealii::complete_index_set(n);
      serial_matrix.reinit(all, all, pattern, MPI_COMM_SELF);
      serial_rhs.reinit(all, MPI_COMM_SELF);
      serial_solution.reinit(all, MPI_COMM_SELF);
      // Values are copied into Epetra's rows as they are stored: check that they are stored in
      // the CSR order above.
      const Epetra_CrsMatrix &S = serial_matrix.trilinos_matrix();
      for (unsigned int r = 0; r < n; ++r)
      {
        int     length;
        double *values;
        int    *columns;
        S.ExtractMyRowView(r, length, values, columns);
        AssertThrow(length == static_cast<int>(row_start[r + 1] - row_start[r]),
                    dealii::ExcInternalError());
        for (int e = 0; e < length; ++e)
          AssertThrow(static_cast<global_dof_index>(
                          dealii::TrilinosWrappers::global_column_index(S, columns[e])) ==
                          column[row_start[r] + e],
                      dealii::ExcInternalError());
      }
    }


    template <int dim>
    template <class Matrix, class Vector>
    unsigned int
    PressurePoisson<dim>::solve_with_amg(const Matrix       &A,
                                         Vector             &x,
                                         const Vector       &b,
                                         const std::uint64_t signature)
    {
      if (!amg || !parameters.reuse_amg || signature != constraint_signature)
      {
        dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
        data.elliptic              = true;
        data.higher_order_elements = false;
        data.smoother_sweeps       = 2;
        data.aggregation_threshold = 0.02;
        amg                        = std::make_unique<dealii::TrilinosWrappers::PreconditionAMG>();
        amg->initialize(A, data);
        constraint_signature = signature;
        ++n_amg_setups;
      }
      x                 = 0;
      const double norm = b.l2_norm();
      if (!(norm > 0))
        return 0;
      dealii::SolverControl    control(parameters.max_iterations, parameters.tolerance * norm);
      dealii::SolverCG<Vector> cg(control);
      try
      {
        cg.solve(A, x, b, *amg);
      }
      catch (const dealii::SolverControl::NoConvergence &e)
      {
        throw NoConvergence{e.last_step, e.last_residual, parameters.tolerance * norm};
      }
      return control.last_step();
    }


    template <int dim>
    void
    PressurePoisson<dim>::solve_gathered(const std::vector<double> &fixed_value,
                                         const std::uint64_t        signature)
    {
      const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(grid.comm);
      {
        std::size_t             k = 0;
        const Epetra_CrsMatrix &A = matrix.trilinos_matrix();
        const Epetra_Vector    &b = *rhs.trilinos_vector()(0);
        for (int row = 0; row < A.NumMyRows(); ++row)
        {
          int     length;
          double *values;
          int    *columns;
          A.ExtractMyRowView(row, length, values, columns);
          send[k++] = b[row];
          send[k++] = fixed_value[row];
          for (int e = 0; e < length; ++e)
            send[k++] = values[e];
        }
        AssertDimension(k, send.size());
        const int ierr = MPI_Gatherv(send.data(),
                                     static_cast<int>(send.size()),
                                     MPI_DOUBLE,
                                     received.data(),
                                     counts.data(),
                                     offsets.data(),
                                     MPI_DOUBLE,
                                     0,
                                     grid.comm);
        AssertThrowMPI(ierr);
      }

      // On rank 0: the system in the position numbering, constraints eliminated symmetrically
      // in a fixed order, solved; everyone gets [status, iterations, residual, limit, dp by
      // global node].
      const unsigned int n = grid.dof_handler.n_dofs();
      broadcast.assign(4 + n, 0.0);
      if (rank == 0)
      {
        std::vector<double> &b = gathered_rhs, &fixed = gathered_fixed;
        b.assign(n, 0.0);
        fixed.assign(n, 0.0);
        std::size_t k = 0, e = 0;
        for (std::size_t row = 0; row < gathered_row.size(); ++row)
        {
          const unsigned int r = gathered_row[row];
          b[r]                 = received[k++];
          fixed[r]             = received[k++];
          for (unsigned int l = 0; l < gathered_length[row]; ++l)
            value[gathered_position[e++]] = received[k++];
        }
        double       scale  = 0;
        unsigned int n_free = 0;
        for (unsigned int r = 0; r < n; ++r)
          if (std::isnan(fixed[r]))
          {
            scale += std::abs(value[diagonal[r]]);
            ++n_free;
          }
        scale = n_free > 0 && scale > 0 ? scale / n_free : 1.0;
        for (unsigned int r = 0; r < n; ++r)
        {
          if (!std::isnan(fixed[r]))
          {
            for (unsigned int l = row_start[r]; l < row_start[r + 1]; ++l)
              value[l] = 0;
            value[diagonal[r]] = scale;
            b[r]               = scale * fixed[r];
            continue;
          }
          for (unsigned int l = row_start[r]; l < row_start[r + 1]; ++l)
            if (!std::isnan(fixed[column[l]]))
            {
              b[r] -= value[l] * fixed[column[l]];
              value[l] = 0;
            }
        }
        // Writing through Epetra's row views keeps the matrix (and the AMG built on it) in place.
        auto &S   = const_cast<Epetra_CrsMatrix &>(serial_matrix.trilinos_matrix());
        auto &rhs = *serial_rhs.trilinos_vector()(0);
        for (unsigned int r = 0; r < n; ++r)
        {
          int     length;
          double *values;
          int    *columns;
          S.ExtractMyRowView(r, length, values, columns);
          std::copy(value.begin() + row_start[r], value.begin() + row_start[r + 1], values);
          rhs[r] = b[r];
        }
        try
        {
          broadcast[1] = solve_with_amg(serial_matrix, serial_solution, serial_rhs, signature);
        }
        catch (const NoConvergence &failure)
        {
          broadcast[0] = 1;
          broadcast[1] = failure.last_step;
          broadcast[2] = failure.last_residual;
          broadcast[3] = failure.limit;
        }
        for (unsigned int r = 0; r < n; ++r)
          broadcast[4 + by_position[r]] = std::isnan(fixed[r]) ? serial_solution[r] : fixed[r];
      }
      const int ierr =
          MPI_Bcast(broadcast.data(), static_cast<int>(broadcast.size()), MPI_DOUBLE, 0, grid.comm);
      AssertThrowMPI(ierr);
      if (broadcast[0] != 0)
        throw NoConvergence{static_cast<unsigned int>(broadcast[1]), broadcast[2], broadcast[3]};
      total_iterations += static_cast<unsigned int>(broadcast[1]);
      for (const auto i : grid.locally_owned_dofs)
        solution[i] = broadcast[4 + i];
      solution.compress(dealii::VectorOperation::insert);
    }


    template <int dim>
    void
    PressurePoisson<dim>::assemble_exactly(const ParticleGridWeights<dim>          &weights,
                                           const PointData<PressurePointData<dim>> &points)
    {
      AssertDimension(local_row_start.size(), weights.relevant_nodes.size() + 1);
      ++assembly_pass;
      const std::size_t n_rows = weights.relevant_nodes.size(), n_entries = local_column.size();
      tbb::parallel_for(
          tbb::blocked_range<unsigned int>(0, points.size(), points_per_task),
          [&](const tbb::blocked_range<unsigned int> &range)
          {
            AssemblySink &sink = assembly_sinks.local();
            if (sink.pass != assembly_pass)
            {
              sink.sums.start_from(sums);
              sink.matrix.assign(n_entries, 0.0);
              sink.rhs.assign(n_rows, 0.0);
              sink.pass = assembly_pass;
            }
            for (unsigned int p = range.begin(); p < range.end(); ++p)
            {
              const unsigned int  b = weights.begin(p), n = weights.end(p) - b;
              const auto         &data       = points[p];
              const unsigned int  cell       = weights.home_cell[p];
              const unsigned int  patch_size = weights.patch(cell).size();
              const unsigned int *table      = entry_table.data() + table_start[cell];
              for (unsigned int i = 0; i < n; ++i)
              {
                const double                  S_i       = weights.value[b + i];
                const dealii::Tensor<1, dim> &G_i       = weights.gradient[b + i];
                const unsigned int            row       = weights.local_node[b + i];
                const unsigned int           *positions = table + patch_size * weights.slot[b + i];
                for (unsigned int j = 0; j < n; ++j)
                  sink.matrix[positions[weights.slot[b + j]]] +=
                      sink.sums(0,
                                data.volume * (data.diffusion * (G_i * weights.gradient[b + j]) +
                                               data.storage * S_i * weights.value[b + j]));
                sink.rhs[row] += sink.sums(1, data.volume * (S_i * data.source + G_i * data.flux));
              }
            }
          });
      total_matrix.assign(n_entries, 0.0);
      total_rhs.assign(n_rows, 0.0);
      for (AssemblySink &sink : assembly_sinks)
        if (sink.pass == assembly_pass)
        {
          for (std::size_t e = 0; e < n_entries; ++e)
            total_matrix[e] += sink.matrix[e];
          for (std::size_t r = 0; r < n_rows; ++r)
            total_rhs[r] += sink.rhs[r];
          sums.absorb(sink.sums);
        }
      // Rows that this rank's points reached, owned or not (compress sends the others).
      for (std::size_t r = 0; r < n_rows; ++r)
      {
        const unsigned int begin = local_row_start[r], length = local_row_start[r + 1] - begin;
        bool               any = false;
        for (unsigned int e = begin; e < begin + length && !any; ++e)
          any = total_matrix[e] != 0;
        if (any)
          matrix.add(weights.relevant_nodes[r],
                     length,
                     local_column.data() + begin,
                     total_matrix.data() + begin,
                     false,
                     true);
      }
      rhs.add(weights.relevant_nodes, total_rhs);
    }


    template <int dim>
    void
    PressurePoisson<dim>::solve(
        const ParticleGridWeights<dim>                                        &weights,
        const PointData<PressurePointData<dim>>                               &points,
        const NodalVector                                                     &nodal_mass,
        const std::vector<std::pair<dealii::types::global_dof_index, double>> &prescribed,
        NodalVector                                                           &dp,
        dealii::TimerOutput                                                   &timer)
    {
      if (!pattern_ready)
        reinit(weights);
      AssertDimension(points.size(), weights.n_points());
      const bool gathered = grid.rank_independent;

      dealii::AffineConstraints<double> constraints;
      std::uint64_t                     signature = 0;
      std::vector<double>               fixed_value;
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
        {
          const bool fixed = constraints.is_constrained(i);
          if (fixed)
            signature += (i + 1) * 0x9E3779B97F4A7C15ull ^ (nodal_mass[i] > 0 ? 1 : 2);
          if (gathered)
            fixed_value.push_back(fixed ? constraints.get_inhomogeneity(i)
                                        : std::numeric_limits<double>::quiet_NaN());
        }
        signature = dealii::Utilities::MPI::sum(signature, grid.comm);

        dealii::FullMatrix<double>                   local_matrix;
        dealii::Vector<double>                       local_rhs;
        std::vector<dealii::types::global_dof_index> dofs;
        const auto                                   assembly_pass = [&]()
        {
          matrix = 0;
          rhs    = 0;
          if (gathered)
            assemble_exactly(weights, points);
          else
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
                  local_matrix(i, j) =
                      sums(0,
                           data.volume * (data.diffusion * (G_i * weights.gradient[b + j]) +
                                          data.storage * S_i * weights.value[b + j]));
                local_rhs(i) = sums(1, data.volume * (S_i * data.source + G_i * data.flux));
              }
              // Without exact sums the constraints are applied here; exact sums are
              // assembled as they are and the constraints eliminated on rank 0.
              constraints.distribute_local_to_global(local_matrix, local_rhs, dofs, matrix, rhs);
            }
          matrix.compress(dealii::VectorOperation::add);
          rhs.compress(dealii::VectorOperation::add);
        };
        sums.sum(grid.comm, assembly_pass);
        if (!gathered)
        {
          // Rows that no point reached: identity, so that the system stays regular.
          for (const auto i : grid.locally_owned_dofs)
            if (constraints.is_constrained(i) && matrix.diag_element(i) == 0)
              matrix.set(i, i, 1.0);
          matrix.compress(dealii::VectorOperation::insert);
        }
      }

      {
        dealii::TimerOutput::Scope t(timer, "PPE solve");
        try
        {
          if (gathered)
            solve_gathered(fixed_value, signature);
          else
          {
            total_iterations += solve_with_amg(matrix, solution, rhs, signature);
            constraints.distribute(solution);
          }
        }
        catch (const NoConvergence &failure)
        {
          AssertThrow(
              false,
              dealii::ExcMessage("The pressure Poisson equation did not converge in " +
                                 std::to_string(failure.last_step) + " CG iterations (residual " +
                                 std::to_string(failure.last_residual) + " against " +
                                 std::to_string(failure.limit) +
                                 "). Raise 'Hydraulics/Maximum iterations' or the tolerance."));
        }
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
