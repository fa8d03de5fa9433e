#include <frost/mpm/exact_sum.h>
#include <frost/mpm/point_order.h>
#include <frost/mpm/shape_functions.h>

#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace frost
{
  namespace mpm
  {
    template <int dim>
    ParticleGridWeights<dim>::ParticleGridWeights(const BackgroundGrid<dim> &grid)
        : grid(grid)
        , mesh_connection(grid.mesh_changed.connect([this]() { reinit(); }))
    {
    }


    template <int dim>
    void
    ParticleGridWeights<dim>::reinit()
    {
      const auto &tria = grid.triangulation;
      // The weights of the old mesh are void, and so is their numbering of the points.
      start_numbering();
      offsets.clear();
      node.clear();
      value.clear();
      gradient.clear();
      offset.clear();
      home_cell.clear();
      local_node.clear();
      slot.clear();
      cells.assign(tria.n_active_cells(), CellData());
      relevant = grid.locally_relevant_dofs;
      relevant_nodes.clear();
      for (const auto i : relevant)
        relevant_nodes.push_back(i);
      node_position.assign(relevant.n_elements(), dealii::Point<dim>());
      const auto vertex_cells = dealii::GridTools::vertex_to_cell_map(tria);
      for (const auto &cell : grid.dof_handler.active_cell_iterators())
      {
        if (cell->is_artificial())
          continue;
        CellData &data = cells[cell->active_cell_index()];
        data.valid     = true;
        data.lower     = cell->vertex(0);
        for (unsigned int d = 0; d < dim; ++d)
          data.extent[d] = cell->extent_in_direction(d);
        data.dofs.resize(grid.fe.n_dofs_per_cell());
        cell->get_dof_indices(data.dofs);
        for (unsigned int v = 0; v < cell->n_vertices(); ++v)
          node_position[relevant.index_within_set(data.dofs[v])] = cell->vertex(v);
        std::set<unsigned int> neighbors;
        for (unsigned int v = 0; v < cell->n_vertices(); ++v)
          for (const auto &other : vertex_cells[cell->vertex_index(v)])
            if (!other->is_artificial() && other->active_cell_index() != cell->active_cell_index())
              neighbors.insert(other->active_cell_index());
        data.neighbors.assign(neighbors.begin(), neighbors.end());
      }
      // The neighbours in the order of their lower corners (y, then x): the order in which a
      // point's pieces are summed then does not depend on the local numbering of the cells,
      // which differs between partitions of an adapted forest.
      for (auto &data : cells)
        std::sort(data.neighbors.begin(),
                  data.neighbors.end(),
                  [&](const unsigned int a, const unsigned int b)
                  { return position_less(cells[a].lower, cells[b].lower); });
      for (const auto &cell : grid.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          build_patch(cells[cell->active_cell_index()]);
    }


    template <int dim>
    void
    ParticleGridWeights<dim>::build_patch(CellData &data) const
    {
      data.patch.clear();
      data.vertices.clear();
      data.masters.clear();
      auto slot_of = [&](const dealii::types::global_dof_index dof)
      {
        const auto found = std::find(data.patch.begin(), data.patch.end(), dof);
        if (found != data.patch.end())
          return static_cast<unsigned short>(found - data.patch.begin());
        data.patch.push_back(dof);
        return static_cast<unsigned short>(data.patch.size() - 1);
      };
      auto resolve = [&](const std::vector<dealii::types::global_dof_index> &dofs)
      {
        for (const auto dof : dofs)
        {
          typename CellData::Vertex vertex;
          if (grid.constraints.is_constrained(dof))
          {
            const auto &entries = *grid.constraints.get_constraint_entries(dof);
            AssertThrow(!entries.empty() && entries.size() < 65536, dealii::ExcInternalError());
            vertex.first_master = data.masters.size();
            vertex.n_masters    = entries.size();
            for (const auto &[master, w] : entries)
              data.masters.push_back({w, slot_of(master)});
          }
          else
            vertex.slot = slot_of(dof);
          data.vertices.push_back(vertex);
        }
      };
      resolve(data.dofs);
      for (const unsigned int other : data.neighbors)
        resolve(cells[other].dofs);
      AssertThrow(data.patch.size() < 65536, dealii::ExcInternalError());
      // A master of a hanging node on a ghost neighbour's far side can lie outside the locally
      // relevant nodes on some partitions; no point of this cell reaches it (compute_block
      // checks), and the pressure equation's table skips it.
      data.patch_local.resize(data.patch.size());
      for (unsigned int k = 0; k < data.patch.size(); ++k)
        data.patch_local[k] = relevant.is_element(data.patch[k])
                                  ? relevant.index_within_set(data.patch[k])
                                  : dealii::numbers::invalid_unsigned_int;
    }


    template <int dim>
    void
    ParticleGridWeights<dim>::add_overlap(const CellData           &home,
                                          const unsigned int        q,
                                          const CellData           &cell,
                                          const dealii::Point<dim> &x_p,
                                          const dealii::Point<dim> &a,
                                          const dealii::Point<dim> &b,
                                          const bool                point_only,
                                          Scratch                  &scratch) const
    {
      // Per direction: the integrals I0, I1 of the two 1D hat functions over the overlap and the
      // integrals D0, D1 of their derivatives (for a point: values and derivatives).
      double I[dim][2], D[dim][2];
      double piece = 1;
      for (unsigned int d = 0; d < dim; ++d)
      {
        const double H = cell.extent[d], x0 = cell.lower[d];
        if (point_only)
        {
          const double xi = (x_p[d] - x0) / H;
          I[d][0]         = 1 - xi;
          I[d][1]         = xi;
          D[d][0]         = -1 / H;
          D[d][1]         = 1 / H;
        }
        else
        {
          const double lo = std::max(a[d], x0), hi = std::min(b[d], x0 + H);
          if (!(hi > lo))
            return;
          const double xa = (lo - x0) / H, xb = (hi - x0) / H;
          I[d][1] = 0.5 * H * (xb * xb - xa * xa);
          I[d][0] = (hi - lo) - I[d][1];
          D[d][1] = xb - xa;
          D[d][0] = -D[d][1];
          piece *= hi - lo;
        }
      }
      scratch.volume += point_only ? 1.0 : piece;

      // The first contribution to a slot makes its entry; the entries are thus in the order in
      // which the point reaches their nodes.
      auto add = [&](const unsigned short slot, const double s, const dealii::Tensor<1, dim> &g)
      {
        int &k = scratch.entry_of_slot[slot];
        if (k >= 0)
        {
          scratch.value[k] += s;
          scratch.gradient[k] += g;
          return;
        }
        k = scratch.slot.size();
        scratch.slot.push_back(slot);
        scratch.value.push_back(s);
        scratch.gradient.push_back(g);
      };

      const unsigned int n_vertices = cell.dofs.size();
      for (unsigned int v = 0; v < n_vertices; ++v)
      {
        // FE_Q(1) numbers the vertices of a box lexicographically: bit d of v selects the hat.
        double                 s = 1;
        dealii::Tensor<1, dim> g;
        for (unsigned int d = 0; d < dim; ++d)
          s *= I[d][(v >> d) & 1];
        for (unsigned int d = 0; d < dim; ++d)
        {
          g[d] = D[d][(v >> d) & 1];
          for (unsigned int e = 0; e < dim; ++e)
            if (e != d)
              g[d] *= I[e][(v >> e) & 1];
        }
        const auto &vertex = home.vertices[n_vertices * q + v];
        if (vertex.n_masters == 0)
          add(vertex.slot, s, g);
        else
        {
          // A hanging node: its weight goes to its masters.
          scratch.constrained = true;
          for (unsigned int e = vertex.first_master; e < vertex.first_master + vertex.n_masters;
               ++e)
          {
            const double w = home.masters[e].weight;
            add(home.masters[e].slot, w * s, w * g);
          }
        }
      }
    }


    template <int dim>
    void
    ParticleGridWeights<dim>::compute(const MaterialPoints<dim> &points,
                                      const ShapeFunctionType    type)
    {
      if (cells.empty())
        reinit();
      const unsigned int n = points.particle_handler.n_locally_owned_particles();
      offsets.resize(n + 1);
      node.clear();
      value.clear();
      gradient.clear();
      offset.clear();
      home_cell.clear();
      local_node.clear();
      slot.clear();
      node.reserve(n * (type == ShapeFunctionType::gimp ? 9 : 4));
      start_numbering();
      ids.reserve(n);
      point_iterators.clear();
      point_iterators.reserve(n);
      for (auto it = points.particle_handler.begin(); it != points.particle_handler.end(); ++it)
      {
        point_iterators.push_back(it);
        home_cell.push_back(it->get_surrounding_cell()->active_cell_index());
        ids.push_back(it->get_id());
      }
      // The entries of blocks of points on threads, then joined in the points' order: the same
      // arrays as one loop over the points.
      const unsigned int n_blocks = (n + points_per_task - 1) / points_per_task;
      if (blocks.size() < n_blocks)
        blocks.resize(n_blocks);
      tbb::parallel_for(tbb::blocked_range<unsigned int>(0, n_blocks, 1),
                        [&](const tbb::blocked_range<unsigned int> &range)
                        {
                          for (unsigned int k = range.begin(); k < range.end(); ++k)
                            compute_block(k * points_per_task,
                                          std::min(n, (k + 1) * points_per_task),
                                          type,
                                          blocks[k]);
                        });
      offsets[0] = 0;
      for (unsigned int k = 0, p = 0; k < n_blocks; ++k)
      {
        const Block &block = blocks[k];
        node.insert(node.end(), block.node.begin(), block.node.end());
        value.insert(value.end(), block.value.begin(), block.value.end());
        gradient.insert(gradient.end(), block.gradient.begin(), block.gradient.end());
        offset.insert(offset.end(), block.offset.begin(), block.offset.end());
        local_node.insert(local_node.end(), block.local_node.begin(), block.local_node.end());
        slot.insert(slot.end(), block.slot.begin(), block.slot.end());
        for (const unsigned int count : block.n_entries)
        {
          offsets[p + 1] = offsets[p] + count;
          ++p;
        }
      }
      AssertDimension(offsets[n], node.size());

      // Exact sums need fewer than 2^headroom_bits terms at a node (ExactSums).
      if (grid.rank_independent)
      {
        dealii::LinearAlgebra::distributed::Vector<double> count(grid.locally_owned_dofs,
                                                                 grid.locally_relevant_dofs,
                                                                 grid.comm);
        for (const auto i : node)
          count(i) += 1;
        count.compress(dealii::VectorOperation::add);
        const double most = count.linfty_norm();
        // Half the bound: boundary-face terms come on top of the points'.
        const double limit = std::ldexp(1.0, ExactSums::headroom_bits - 1);
        AssertThrow(
            most <= limit,
            dealii::ExcMessage("The points of " + std::to_string(static_cast<unsigned long>(most)) +
                               " material points reach one grid node, more than the " +
                               std::to_string(static_cast<unsigned long>(limit)) +
                               " for which rank-independent sums are exact. Use fewer points per "
                               "cell or set 'Grid/Rank-independent results = false'."));
      }
    }

    template <int dim>
    void
    ParticleGridWeights<dim>::compute_block(const unsigned int      begin,
                                            const unsigned int      end,
                                            const ShapeFunctionType type,
                                            Block                  &block) const
    {
      using Layout = PropertyLayout<dim>;
      block.n_entries.clear();
      block.node.clear();
      block.value.clear();
      block.gradient.clear();
      block.offset.clear();
      block.local_node.clear();
      block.slot.clear();
      Scratch &scratch = block.scratch;
      for (unsigned int p = begin; p < end; ++p)
      {
        scratch.slot.clear();
        scratch.value.clear();
        scratch.gradient.clear();
        scratch.volume           = 0;
        scratch.constrained      = false;
        auto            particle = point_iterators[p];
        const auto      props    = particle->get_properties();
        const auto      x_p      = particle->get_location();
        const CellData &home     = cells[home_cell[p]];
        Assert(!home.vertices.empty(), dealii::ExcInternalError());
        if (scratch.entry_of_slot.size() < home.patch.size())
          scratch.entry_of_slot.resize(home.patch.size(), -1);
        if (type == ShapeFunctionType::standard)
          add_overlap(home, 0, home, x_p, x_p, x_p, true, scratch);
        else
        {
          dealii::Point<dim> a = x_p, b = x_p;
          for (unsigned int d = 0; d < dim; ++d)
          {
            a[d] -= props[Layout::domain_half_length + d];
            b[d] += props[Layout::domain_half_length + d];
          }
          add_overlap(home, 0, home, x_p, a, b, false, scratch);
          for (unsigned int q = 0; q < home.neighbors.size(); ++q)
            add_overlap(home, q + 1, cells[home.neighbors[q]], x_p, a, b, false, scratch);
        }
        for (const unsigned short slot : scratch.slot)
          scratch.entry_of_slot[slot] = -1;
        const double inverse_volume = 1.0 / scratch.volume;
        // The entries in an order of the nodes' positions, so that the sums over a point's
        // nodes (grid to point) do not depend on how the DoFs are numbered: next to a hanging
        // node the order of its masters would otherwise follow the partition.
        auto &order = scratch.order;
        order.resize(scratch.slot.size());
        for (unsigned int k = 0; k < order.size(); ++k)
          order[k] = k;
        if (scratch.constrained && grid.rank_independent)
          std::sort(order.begin(),
                    order.end(),
                    [&](const unsigned int i, const unsigned int j)
                    {
                      return position_less(node_position[home.patch_local[scratch.slot[i]]],
                                           node_position[home.patch_local[scratch.slot[j]]]);
                    });
        for (const unsigned int k : order)
        {
          const unsigned short slot = scratch.slot[k];
          const unsigned int   j    = home.patch_local[slot];
          AssertThrow(j != dealii::numbers::invalid_unsigned_int,
                      dealii::ExcMessage("A material point reaches grid node " +
                                         std::to_string(home.patch[slot]) +
                                         ", which is not among this rank's locally relevant "
                                         "nodes."));
          block.node.push_back(home.patch[slot]);
          block.value.push_back(scratch.value[k] * inverse_volume);
          block.gradient.push_back(scratch.gradient[k] * inverse_volume);
          block.local_node.push_back(j);
          block.slot.push_back(slot);
          block.offset.push_back(node_position[j] - x_p);
        }
        block.n_entries.push_back(scratch.slot.size());
      }
    }


    template <int dim>
    void
    ParticleGridWeights<dim>::add_couplings(dealii::DynamicSparsityPattern &pattern) const
    {
      std::vector<dealii::types::global_dof_index> patch;
      for (unsigned int c = 0; c < cells.size(); ++c)
      {
        if (!cells[c].valid)
          continue;
        patch.clear();
        auto add = [&](const dealii::types::global_dof_index dof)
        {
          patch.push_back(dof);
          if (grid.constraints.is_constrained(dof))
            for (const auto &entry : *grid.constraints.get_constraint_entries(dof))
              patch.push_back(entry.first);
        };
        for (const auto dof : cells[c].dofs)
          add(dof);
        for (const unsigned int other : cells[c].neighbors)
          for (const auto dof : cells[other].dofs)
            add(dof);
        std::sort(patch.begin(), patch.end());
        patch.erase(std::unique(patch.begin(), patch.end()), patch.end());
        for (const auto i : patch)
          if (pattern.row_index_set().is_element(i))
            pattern.add_entries(i, patch.begin(), patch.end(), true);
      }
    }

    template <int dim>
    void
    ParticleGridWeights<dim>::shape_values_at(
        const unsigned int                                               p,
        const dealii::Point<dim>                                        &x_in,
        std::vector<std::pair<dealii::types::global_dof_index, double>> &out) const
    {
      dealii::Point<dim> x = x_in;
      for (unsigned int d = 0; d < dim; ++d)
        x[d] = std::clamp(x[d], grid.lower[d], grid.upper[d]);
      const CellData *cell   = &cells[home_cell[p]];
      auto            inside = [&](const CellData &c)
      {
        for (unsigned int d = 0; d < dim; ++d)
          if (x[d] < c.lower[d] - 1e-12 * c.extent[d] ||
              x[d] > c.lower[d] + c.extent[d] * (1 + 1e-12))
            return false;
        return true;
      };
      if (!inside(*cell))
        for (const unsigned int other : cell->neighbors)
          if (inside(cells[other]))
          {
            cell = &cells[other];
            break;
          }
      for (unsigned int v = 0; v < cell->dofs.size(); ++v)
      {
        double N = 1;
        for (unsigned int d = 0; d < dim; ++d)
        {
          const double xi = std::clamp((x[d] - cell->lower[d]) / cell->extent[d], 0.0, 1.0);
          N *= ((v >> d) & 1) ? xi : 1 - xi;
        }
        const auto dof = cell->dofs[v];
        if (grid.constraints.is_constrained(dof))
          for (const auto &[master, w] : *grid.constraints.get_constraint_entries(dof))
            out.emplace_back(master, w * N);
        else
          out.emplace_back(dof, N);
      }
    }

    template class ParticleGridWeights<2>;
  } // namespace mpm
} // namespace frost
