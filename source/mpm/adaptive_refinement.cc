#include <frost/base/input_error.h>
#include <frost/mpm/adaptive_refinement.h>
#include <frost/mpm/boundary_conditions.h>
#include <frost/mpm/point_order.h>

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace frost
{
  namespace mpm
  {
    namespace
    {
      /// Cost of one point in the forest's repartitioning (deal.II adds a base cost per cell).
      constexpr unsigned int point_weight = 1000;

      /// A point made by a split or a merge, before it is inserted.
      template <int dim>
      struct NewPoint
      {
        dealii::Point<dim>                                        x, reference;
        dealii::types::particle_index                             id;
        typename dealii::Triangulation<dim>::active_cell_iterator cell;
        std::vector<double>                                       properties;
      };

      /// Replaces the points @p removed by @p added; the added ones lie in their cell or a
      /// neighbour (on this rank or another), where the sort takes them.
      template <int dim>
      void
      replace_points(
          dealii::Particles::ParticleHandler<dim> &handler,
          const std::vector<typename dealii::Particles::ParticleHandler<dim>::particle_iterator>
                                           &removed,
          const std::vector<NewPoint<dim>> &added)
      {
        handler.remove_particles(removed);
        for (const NewPoint<dim> &p : added)
          handler.insert_particle(p.x,
                                  p.reference,
                                  p.id,
                                  p.cell,
                                  dealii::make_array_view(p.properties));
        handler.sort_particles_into_subdomains_and_cells();
        handler.update_cached_numbers();
      }
    } // namespace


    template <int dim>
    AdaptiveRefinement<dim>::AdaptiveRefinement(BackgroundGrid<dim>                &grid,
                                                MaterialPoints<dim>                &points,
                                                const AdaptiveRefinementParameters &parameters,
                                                const unsigned int points_per_direction)
        : grid(grid)
        , points(points)
        , parameters(parameters)
        , points_per_direction(points_per_direction)
        , region(std::make_unique<Expression<dim>>(parameters.region,
                                                   "Grid/Adaptive refinement/Region"))
        , level_function(
              std::make_unique<Expression<dim>>(parameters.level_function,
                                                "Grid/Adaptive refinement/Level function"))
    {
      using Tria = dealii::Triangulation<dim>;
      // The weight of a cell is that of the points it will hold: a refined cell's points are
      // split, so each child holds as many as its parent did.
      weight_connection = grid.triangulation.signals.weight.connect(
          [this](const typename Tria::cell_iterator &cell,
                 const typename Tria::CellStatus     status) -> unsigned int
          {
            std::size_t n = 0;
            if (status == Tria::CELL_COARSEN)
            {
              for (unsigned int c = 0; c < cell->n_children(); ++c)
                n += this->points.particle_handler.n_particles_in_cell(cell->child(c));
            }
            else if (status == Tria::CELL_REFINE)
            {
              n = this->points.particle_handler.n_particles_in_cell(cell);
              if (!this->parameters.split_points)
                n /= cell->n_children();
            }
            else
              n = this->points.particle_handler.n_particles_in_cell(cell);
            return static_cast<unsigned int>(n) * point_weight;
          });
    }


    template <int dim>
    AdaptiveRefinement<dim>::~AdaptiveRefinement()
    {
      weight_connection.disconnect();
    }


    template <int dim>
    double
    AdaptiveRefinement<dim>::least_level(
        const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
        const double                                                     time,
        std::string                                                     &error) const
    {
      const double least = level_function->value(cell->center(), time);
      if (!std::isfinite(least) && error.empty())
      {
        std::ostringstream where;
        where << "Entry 'Grid/Adaptive refinement/Level function' (" << level_function->text()
              << ") is " << least << " at the centre (" << cell->center()
              << ") of a cell at t = " << time
              << "; it must give a finite level (at most 'Maximum level' is used) everywhere "
                 "in the grid.";
        error = where.str();
      }
      return least;
    }


    template <int dim>
    std::pair<unsigned long long, unsigned long long>
    AdaptiveRefinement<dim>::flag_cells(const double time, const bool pinned_only)
    {
      using Layout                = PropertyLayout<dim>;
      using Indicator             = AdaptiveRefinementParameters::Indicator;
      const auto        &P        = parameters;
      unsigned long long n_refine = 0, n_coarsen = 0;
      std::string        error;
      for (const auto &cell : grid.triangulation.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        cell->clear_refine_flag();
        cell->clear_coarsen_flag();
        const bool is_pinned = pinned && pinned(cell);
        if (pinned_only || is_pinned)
        {
          if (is_pinned && cell->level() < static_cast<int>(P.maximum_level))
          {
            cell->set_refine_flag();
            ++n_refine;
          }
          continue;
        }
        // The indicators from the cell's points: extremes, independent of the points' order.
        double       T_min = std::numeric_limits<double>::infinity(), T_max = -T_min;
        double       S_min = T_min, S_max = -T_min, p_min = T_min, p_max = -T_min, strain_max = 0;
        bool         in_band  = false;
        unsigned int n_points = 0;
        for (const auto &particle : points.particle_handler.particles_in_cell(cell))
        {
          const auto   props = particle.get_properties();
          const double T     = props[Layout::temperature];
          const double S_c   = 1.0 - props[Layout::liquid_saturation];
          T_min              = std::min(T_min, T);
          T_max              = std::max(T_max, T);
          S_min              = std::min(S_min, S_c);
          S_max              = std::max(S_max, S_c);
          p_min              = std::min(p_min, props[Layout::pore_pressure]);
          p_max              = std::max(p_max, props[Layout::pore_pressure]);
          in_band |= S_c > P.ice_saturation_band[0] && S_c < P.ice_saturation_band[1];
          double e2 = 0;
          for (unsigned int c = 0; c < Layout::n_sym; ++c)
          {
            const double e = props[Layout::strain + c];
            e2 += (c < dim ? 1.0 : 2.0) * e * e;
          }
          strain_max = std::max(strain_max, std::sqrt(e2));
          ++n_points;
        }
        const double h      = cell->minimum_vertex_distance();
        bool         refine = false, keep = false;
        const auto   consider = [&](const double value, const double threshold)
        {
          refine |= value >= threshold;
          keep |= value >= P.coarsening_fraction * threshold;
        };
        if (n_points > 0)
        {
          if (P.uses(Indicator::temperature_gradient))
            consider((T_max - T_min) / h, P.temperature_gradient);
          if (P.uses(Indicator::ice_saturation_gradient))
            consider((S_max - S_min) / h, P.ice_saturation_gradient);
          if (P.uses(Indicator::strain))
            consider(strain_max, P.strain);
          if (P.uses(Indicator::pore_pressure_gradient))
            consider((p_max - p_min) / h, P.pore_pressure_gradient);
          if (P.uses(Indicator::ice_saturation_band) && in_band)
            refine = keep = true;
        }
        if (P.uses(Indicator::region) && region->value(cell->center(), time) != 0.0)
          refine = keep = true;
        if (P.uses(Indicator::level_function))
        {
          // The least level here: a cell below it is refined, a cell at it is not coarsened.
          const double least = least_level(cell, time, error);
          const int    level = cell->level();
          if (least >= level + 1)
            refine = keep = true;
          else if (least >= level)
            keep = true;
        }
        if (refine && cell->level() < static_cast<int>(P.maximum_level))
        {
          cell->set_refine_flag();
          ++n_refine;
        }
        else if (!keep && cell->level() > static_cast<int>(P.minimum_level))
        {
          cell->set_coarsen_flag();
          ++n_coarsen;
        }
      }
      throw_on_every_rank(error, grid.comm);
      return {dealii::Utilities::MPI::sum(n_refine, grid.comm),
              dealii::Utilities::MPI::sum(n_coarsen, grid.comm)};
    }


    template <int dim>
    void
    AdaptiveRefinement<dim>::pin(
        std::function<bool(const typename dealii::Triangulation<dim>::active_cell_iterator &)>
            pinned_cells)
    {
      pinned = std::move(pinned_cells);
    }


    template <int dim>
    void
    AdaptiveRefinement<dim>::pin_fixed_temperatures(const std::string &fixed_temperature)
    {
      auto fixed = std::make_shared<std::vector<ScalarCondition<dim>>>(
          parse_scalar_conditions<dim>(fixed_temperature, "Heat transfer/Fixed temperature", true));
      pin(
          [fixed, &grid = grid, maximum = parameters.maximum_level](const auto &cell)
          {
            const unsigned int below =
                maximum > static_cast<unsigned int>(cell->level()) ? maximum - cell->level() : 0;
            const unsigned int n     = 1u << below;
            const double       h     = cell->minimum_vertex_distance() / n;
            const auto         lower = cell->vertex(0);
            const auto         upper = cell->vertex(cell->n_vertices() - 1);
            for (const auto &condition : *fixed)
              for (unsigned int k = 0; k < dealii::Utilities::pow(n + 1, dim); ++k)
              {
                dealii::Point<dim> x;
                for (unsigned int d = 0, rest = k; d < dim; ++d, rest /= n + 1)
                  x[d] = lower[d] + (upper[d] - lower[d]) * (rest % (n + 1)) / n;
                if (condition.region.contains(x, grid, h))
                  return true;
              }
            return false;
          });
    }


    template <int dim>
    void
    AdaptiveRefinement<dim>::adapt_initial_grid(const double                 time,
                                                const std::function<void()> &generate)
    {
      // A level function that is not finite somewhere stops the run here, before any output.
      if (parameters.uses(AdaptiveRefinementParameters::Indicator::level_function))
      {
        std::string error;
        for (const auto &cell : grid.triangulation.active_cell_iterators())
          if (cell->is_locally_owned())
            least_level(cell, time, error);
        throw_on_every_rank(error, grid.comm);
      }
      for (unsigned int cycle = 0;; ++cycle)
      {
        const bool pinned_only = cycle >= parameters.initial_cycles;
        if (pinned_only && !pinned_below_maximum())
          break;
        const auto [n_refine, n_coarsen] = flag_cells(time, pinned_only);
        if (n_refine + n_coarsen == 0)
          break;
        prepare_flags();
        points.particle_handler.clear();
        grid.triangulation.execute_coarsening_and_refinement();
        grid.on_mesh_changed();
        generate();
      }
    }


    template <int dim>
    void
    AdaptiveRefinement<dim>::repartition()
    {
      points.particle_handler.prepare_for_coarsening_and_refinement();
      grid.triangulation.repartition();
      points.particle_handler.unpack_after_coarsening_and_refinement();
      grid.on_mesh_changed();
    }


    template <int dim>
    void
    AdaptiveRefinement<dim>::save(const std::string &file) const
    {
      points.particle_handler.prepare_for_serialization();
      grid.triangulation.save(file);
    }


    template <int dim>
    void
    AdaptiveRefinement<dim>::load_points()
    {
      points.particle_handler.deserialize();
      repartition();
    }


    template <int dim>
    void
    AdaptiveRefinement<dim>::set_material(const physics::MaterialParameters &material)
    {
      enthalpy = std::make_unique<physics::Enthalpy>(material);
    }


    template <int dim>
    bool
    AdaptiveRefinement<dim>::pinned_below_maximum() const
    {
      bool below = false;
      if (pinned)
        for (const auto &cell : grid.triangulation.active_cell_iterators())
          if (cell->is_locally_owned() &&
              cell->level() < static_cast<int>(parameters.maximum_level))
            below |= pinned(cell);
      return dealii::Utilities::MPI::logical_or(below, grid.comm);
    }


    template <int dim>
    void
    AdaptiveRefinement<dim>::prepare_flags()
    {
      auto &tria       = grid.triangulation;
      using Cell       = typename dealii::Triangulation<dim>::active_cell_iterator;
      const auto flags = [](const Cell &cell) -> std::uint8_t
      { return (cell->refine_flag_set() ? 1 : 0) | (cell->coarsen_flag_set() ? 2 : 0); };
      std::vector<std::uint8_t> before;
      for (unsigned int round = 0;; ++round)
      {
        dealii::GridTools::exchange_cell_data_to_ghosts<std::uint8_t, Tria>(
            tria,
            [&](const Cell &cell) -> dealii::std_cxx17::optional<std::uint8_t>
            { return flags(cell); },
            [](const Cell &cell, const std::uint8_t &f)
            {
              cell->clear_refine_flag();
              cell->clear_coarsen_flag();
              if (f & 1)
                cell->set_refine_flag();
              if (f & 2)
                cell->set_coarsen_flag();
            });
        // A ghost cell's family may reach into cells this rank does not see (artificial, no
        // flags): the owner flagged the ghost for coarsening only with its whole family, so its
        // unseen siblings coarsen too.
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_ghost() && cell->coarsen_flag_set() && cell->level() > 0)
          {
            const auto parent = cell->parent();
            for (unsigned int c = 0; c < parent->n_children(); ++c)
            {
              const auto sibling = parent->child(c);
              if (sibling->is_active() && sibling->is_artificial())
                sibling->set_coarsen_flag();
            }
          }
        before.clear();
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_locally_owned())
            before.push_back(flags(cell));
        tria.prepare_coarsening_and_refinement();
        keep_corner_balance();
        bool        changed = false;
        std::size_t k       = 0;
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_locally_owned())
            changed |= flags(cell) != before[k++];
        if (!dealii::Utilities::MPI::logical_or(changed, grid.comm))
          break;
        AssertThrow(round < 100,
                    dealii::ExcMessage("The refinement flags did not settle in 100 rounds."));
      }
    }


    template <int dim>
    void
    AdaptiveRefinement<dim>::keep_corner_balance()
    {
      auto      &tria         = grid.triangulation;
      const auto vertex_cells = dealii::GridTools::vertex_to_cell_map(tria);
      for (const auto &cell : tria.active_cell_iterators())
      {
        if (!cell->is_locally_owned() || !cell->coarsen_flag_set() || cell->level() == 0)
          continue;
        // The parent, at level - 1, may not meet a cell of level + 1 (after this adaptation:
        // a neighbour flagged for coarsening has its whole family flagged) at any of its
        // vertices: those of the children hold them all. Flags are only cleared, and a family
        // unbalanced stays so when others lose flags, so the rounds of prepare_flags() end in
        // the same flags whatever the order of the cells (and the ranks).
        bool unbalanced = false;
        for (const unsigned int v : cell->vertex_indices())
          for (const auto &neighbour : vertex_cells[cell->vertex_index(v)])
            unbalanced |= !neighbour->is_artificial() &&
                          neighbour->level() + (neighbour->refine_flag_set() ? 1 : 0) -
                                  (neighbour->coarsen_flag_set() ? 1 : 0) >
                              cell->level();
        if (unbalanced)
        {
          const auto parent = cell->parent();
          for (unsigned int c = 0; c < parent->n_children(); ++c)
            if (parent->child(c)->is_active())
              parent->child(c)->clear_coarsen_flag();
        }
      }
    }


    template <int dim>
    bool
    AdaptiveRefinement<dim>::adapt(const double time)
    {
      auto &tria                             = grid.triangulation;
      last                                   = Statistics();
      std::tie(last.refined, last.coarsened) = flag_cells(time);
      renamed.clear();
      merge_from.clear();
      split_from.clear();
      bool change = last.refined + last.coarsened > 0;
      if (change)
      {
        // The smoothing (complete families, 2:1 across faces) looks at the neighbours' flags:
        // give the ghost cells their owners' flags and smooth until no rank changes a flag, so
        // that the adapted forest is that of one rank (deal.II 9.4 smooths with the local flags
        // only, and a ghost cell looks unflagged).
        prepare_flags();
        unsigned long long n_refine = 0, n_coarsen = 0;
        for (const auto &cell : tria.active_cell_iterators())
          if (cell->is_locally_owned())
          {
            n_refine += cell->refine_flag_set() ? 1 : 0;
            n_coarsen += cell->coarsen_flag_set() ? 1 : 0;
          }
        last.refined   = dealii::Utilities::MPI::sum(n_refine, grid.comm);
        last.coarsened = dealii::Utilities::MPI::sum(n_coarsen, grid.comm);
        change         = last.refined + last.coarsened > 0;
      }
      if (change)
      {
        points.particle_handler.prepare_for_coarsening_and_refinement();
        tria.execute_coarsening_and_refinement();
        points.particle_handler.unpack_after_coarsening_and_refinement();
        if (parameters.merge_points && last.coarsened > 0)
          last.merged = merge_points();
        if (parameters.split_points)
          for (unsigned long long n = split_points(); n > 0; n = split_points())
            last.split += n;
        std::sort(split_from.begin(),
                  split_from.end(),
                  [](const auto &a, const auto &b) { return a.second < b.second; });
        grid.on_mesh_changed();
        ++n_adaptations;
      }
      last.cells  = tria.n_global_active_cells();
      last.points = points.n_global_points();
      most_cells  = std::max(most_cells, last.cells);
      most_points = std::max(most_points, last.points);
      return change;
    }


    template <int dim>
    unsigned long long
    AdaptiveRefinement<dim>::split_points()
    {
      using Layout                      = PropertyLayout<dim>;
      using Handler                     = dealii::Particles::ParticleHandler<dim>;
      constexpr unsigned int n_children = 1u << dim;
      auto                  &handler    = points.particle_handler;

      // The parents: points whose domain exceeds the target of their cell, k^dim points per
      // cell, by more than sqrt(2) in some direction (between the targets of two levels).
      std::vector<typename Handler::particle_iterator> parents;
      std::vector<dealii::types::particle_index>       parent_ids;
      dealii::types::particle_index                    local_max_id = 0;
      for (auto it = handler.begin(); it != handler.end(); ++it)
      {
        local_max_id     = std::max(local_max_id, it->get_id());
        const auto cell  = it->get_surrounding_cell();
        const auto props = it->get_properties();
        bool       split = false;
        for (unsigned int d = 0; d < dim; ++d)
          split |= props[Layout::domain_half_length + d] >
                   std::sqrt(2.0) * 0.5 * cell->extent_in_direction(d) / points_per_direction;
        if (split)
        {
          parents.push_back(it);
          parent_ids.push_back(it->get_id());
        }
      }
      // Child 0 keeps its parent's id (probes follow it); the others are numbered after the
      // largest id in use, in the order of their parents' ids: the same on any number of ranks.
      const auto gathered = dealii::Utilities::MPI::all_gather(grid.comm, parent_ids);
      std::vector<dealii::types::particle_index> all_ids;
      for (const auto &ids : gathered)
        all_ids.insert(all_ids.end(), ids.begin(), ids.end());
      if (all_ids.empty())
        return 0;
      std::sort(all_ids.begin(), all_ids.end());
      const unsigned long long next = static_cast<unsigned long long>(dealii::Utilities::MPI::max(
                                          static_cast<unsigned long long>(local_max_id),
                                          grid.comm)) +
                                      1;
      const unsigned long long needed = next + (n_children - 1) * all_ids.size();
      if (needed > std::numeric_limits<dealii::types::particle_index>::max())
        throw RunStopped("Grid/Adaptive refinement: splitting " + std::to_string(all_ids.size()) +
                             " points would need point ids beyond the largest this deal.II "
                             "build can hold (" +
                             std::to_string(static_cast<unsigned long long>(
                                 std::numeric_limits<dealii::types::particle_index>::max())) +
                             "). Refine less often or to fewer levels.",
                         1);

      // Every rank lists every child with the point it copies: a parent made by an earlier
      // split of this adaptation passes on its own source.
      {
        std::map<unsigned long long, unsigned long long> source_of;
        for (const auto &[source, child] : split_from)
          source_of.emplace(child, source);
        for (std::size_t r = 0; r < all_ids.size(); ++r)
        {
          const auto parent = static_cast<unsigned long long>(all_ids[r]);
          const auto found  = source_of.find(parent);
          const auto source = found == source_of.end() ? parent : found->second;
          for (unsigned int c = 1; c < n_children; ++c)
            split_from.emplace_back(source, next + (n_children - 1) * r + (c - 1));
        }
      }

      std::vector<NewPoint<dim>> children;
      children.reserve(parents.size() * n_children);
      for (const auto &it : parents)
      {
        const auto        props = it->get_properties();
        const auto        x     = it->get_location();
        const std::size_t rank =
            std::lower_bound(all_ids.begin(), all_ids.end(), it->get_id()) - all_ids.begin();
        for (unsigned int c = 0; c < n_children; ++c)
        {
          NewPoint<dim> child;
          child.properties.assign(props.begin(), props.end());
          auto &q            = child.properties;
          child.x            = x;
          unsigned int faces = static_cast<unsigned int>(q[Layout::boundary_faces]);
          for (unsigned int d = 0; d < dim; ++d)
          {
            const bool   upper = (c >> d) & 1;
            const double l     = q[Layout::domain_half_length + d];
            // The centre of the child's half of the parent's domain, kept inside the grid.
            child.x[d]                        = std::clamp(x[d] + (upper ? 0.5 : -0.5) * l,
                                    grid.lower[d] + 1e-12 * l,
                                    grid.upper[d] - 1e-12 * l);
            q[Layout::domain_half_length + d] = 0.5 * l;
            // The child's domain lies on the parent's domain faces of its own side only.
            faces &= ~(1u << (2 * d + (upper ? 0 : 1)));
          }
          q[Layout::boundary_faces] = faces;
          // Extensive quantities are shared: 1 / 2^dim is exact in binary, so the children's
          // masses, volumes, heat content and momentum add up to the parent's exactly.
          for (const unsigned int k :
               {Layout::volume, Layout::initial_volume, Layout::solid_mass, Layout::liquid_mass})
            q[k] /= n_children;
          child.reference = it->get_reference_location();
          child.cell      = it->get_surrounding_cell();
          child.id        = c == 0 ? it->get_id()
                                   : static_cast<dealii::types::particle_index>(
                                  next + (n_children - 1) * rank + (c - 1));
          children.push_back(std::move(child));
        }
      }
      replace_points(handler, parents, children);
      return all_ids.size();
    }

    template <int dim>
    unsigned long long
    AdaptiveRefinement<dim>::merge_points()
    {
      using Layout                      = PropertyLayout<dim>;
      using Handler                     = dealii::Particles::ParticleHandler<dim>;
      constexpr unsigned int n_children = 1u << dim;
      auto                  &handler    = points.particle_handler;
      const unsigned int     k          = points_per_direction;

      // The small points of each slot (a 1/k-th of its cell per direction), in the order of
      // their positions: the sums below do not depend on the partition or the ids.
      std::vector<typename Handler::particle_iterator> removed;
      std::vector<NewPoint<dim>>                       merged;
      std::vector<std::pair<dealii::types::particle_index, dealii::types::particle_index>>
                                                                               local_renamed;
      std::map<unsigned int, std::vector<typename Handler::particle_iterator>> slots;
      std::vector<std::pair<unsigned long long, unsigned long long>>           local_copies;
      unsigned long long                                                       local_rve_merges = 0;
      double                                                                   largest_jump     = 0;
      for (const auto &cell : grid.triangulation.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        slots.clear();
        const auto lower = cell->vertex(0);
        for (auto it = handler.particles_in_cell(cell).begin();
             it != handler.particles_in_cell(cell).end();
             ++it)
        {
          const auto   props = it->get_properties();
          bool         small = true;
          unsigned int slot  = 0;
          for (unsigned int d = dim; d-- > 0;)
          {
            const double width = cell->extent_in_direction(d) / k;
            small &= props[Layout::domain_half_length + d] * std::sqrt(2.0) < 0.5 * width;
            const int s =
                std::clamp(static_cast<int>(std::floor((it->get_location()[d] - lower[d]) / width)),
                           0,
                           static_cast<int>(k) - 1);
            slot = slot * k + s;
          }
          if (small)
            slots[slot].push_back(it);
        }
        for (auto &[slot, group] : slots)
        {
          if (group.size() != n_children)
            continue;
          // One material, and either all with an RVE or none: a merged point keeps one model.
          const double material_id = group[0]->get_properties()[Layout::material_id];
          const double rve         = group[0]->get_properties()[Layout::rve];
          bool         same        = true;
          for (const auto &it : group)
            same &= it->get_properties()[Layout::material_id] == material_id &&
                    it->get_properties()[Layout::rve] == rve;
          if (!same)
            continue;
          std::sort(group.begin(),
                    group.end(),
                    [](const auto &a, const auto &b)
                    { return position_less(a->get_location(), b->get_location()); });
          NewPoint<dim> m;
          m.properties.assign(Layout::n_properties, 0.0);
          auto  &q = m.properties;
          double V = 0, V0 = 0, m_s = 0, m_l = 0, grains = 0, pores = 0, water = 0, energy = 0;
          dealii::Tensor<1, dim> x_mass, p_s, p_l, u;
          double                 mass  = 0;
          unsigned int           faces = 0;
          m.id                         = group[0]->get_id();
          for (const auto &it : group)
            m.id = std::min(m.id, it->get_id());
          for (const auto &it : group)
            if (it->get_id() != m.id)
              local_renamed.emplace_back(it->get_id(), m.id);
          for (const auto &it : group)
          {
            const auto   props = it->get_properties();
            const double v = props[Layout::volume], phi = props[Layout::porosity];
            const double ms = props[Layout::solid_mass], ml = props[Layout::liquid_mass];
            V += v;
            V0 += props[Layout::initial_volume];
            m_s += ms;
            m_l += ml;
            grains += (1 - phi) * v;
            pores += phi * v;
            water += phi * v * props[Layout::liquid_saturation];
            if (enthalpy)
              energy += v * enthalpy->energy(props[Layout::temperature], phi);
            mass += ms + ml;
            for (unsigned int d = 0; d < dim; ++d)
            {
              x_mass[d] += (ms + ml) * it->get_location()[d];
              p_s[d] += ms * props[Layout::solid_velocity + d];
              p_l[d] += ml * props[Layout::liquid_velocity + d];
              u[d] += ms * props[Layout::displacement + d];
              q[Layout::domain_half_length + d] += props[Layout::domain_half_length + d];
            }
            // Volume-weighted: stresses, strains, gradients, pressure, histories.
            for (const unsigned int c : {Layout::pore_pressure})
              q[c] += v * props[c];
            for (unsigned int c = 0; c < Layout::n_sym; ++c)
            {
              q[Layout::effective_stress + c] += v * props[Layout::effective_stress + c];
              q[Layout::strain + c] += v * props[Layout::strain + c];
            }
            for (unsigned int d = 0; d < dim; ++d)
            {
              q[Layout::temperature_gradient + d] += v * props[Layout::temperature_gradient + d];
              q[Layout::pressure_gradient + d] += v * props[Layout::pressure_gradient + d];
            }
            for (unsigned int c = 0; c < dim * dim; ++c)
              q[Layout::deformation_history + c] += v * props[Layout::deformation_history + c];
            q[Layout::history_ice_saturation] += v * props[Layout::history_ice_saturation];
            q[Layout::temperature] += v * props[Layout::temperature];
            faces |= static_cast<unsigned int>(props[Layout::boundary_faces]);
            removed.push_back(it);
          }
          q[Layout::material_id]       = material_id;
          q[Layout::rve]               = rve;
          q[Layout::volume]            = V;
          q[Layout::initial_volume]    = V0;
          q[Layout::solid_mass]        = m_s;
          q[Layout::liquid_mass]       = m_l;
          q[Layout::porosity]          = 1 - grains / V;
          q[Layout::liquid_saturation] = pores > 0 ? water / pores : 1.0;
          q[Layout::boundary_faces]    = faces;
          q[Layout::pore_pressure] /= V;
          for (unsigned int c = 0; c < Layout::n_sym; ++c)
          {
            q[Layout::effective_stress + c] /= V;
            q[Layout::strain + c] /= V;
          }
          for (unsigned int d = 0; d < dim; ++d)
          {
            q[Layout::temperature_gradient + d] /= V;
            q[Layout::pressure_gradient + d] /= V;
            // The domains of 2^dim children of one parent: twice their mean half-length.
            q[Layout::domain_half_length + d] *= 2.0 / n_children;
            q[Layout::solid_velocity + d]  = m_s > 0 ? p_s[d] / m_s : 0.0;
            q[Layout::liquid_velocity + d] = m_l > 0 ? p_l[d] / m_l : 0.0;
            q[Layout::displacement + d]    = m_s > 0 ? u[d] / m_s : 0.0;
            m.x[d]                         = x_mass[d] / mass;
          }
          if (rve != 0)
          {
            // One RVE goes on for the merged point: that of the point whose stress is nearest
            // (Frobenius norm) the group's volume mean, the first in position order among equals,
            // and the merged point takes its stress, so that point and RVE agree. The distance,
            // relative to the mean, is the error of the rule (doc/mpm.md).
            const double *mean     = &q[Layout::effective_stress];
            const auto    distance = [mean](const double *stress) // nullptr: zero stress
            {
              double d = 0;
              for (unsigned int c = 0; c < Layout::n_sym; ++c)
              {
                const double e = (stress ? stress[c] : 0.0) - mean[c];
                d += (c < dim ? 1.0 : 2.0) * e * e;
              }
              return std::sqrt(d);
            };
            std::size_t kept = 0;
            double      best = std::numeric_limits<double>::infinity();
            for (std::size_t g = 0; g < group.size(); ++g)
            {
              const double d = distance(&group[g]->get_properties()[Layout::effective_stress]);
              if (d < best)
              {
                best = d;
                kept = g;
              }
            }
            const double size = distance(nullptr);
            largest_jump      = std::max(largest_jump, size > 0 ? best / size : 0.0);
            ++local_rve_merges;
            const auto props = group[kept]->get_properties();
            for (unsigned int c = 0; c < Layout::n_sym; ++c)
              q[Layout::effective_stress + c] = props[Layout::effective_stress + c];
            if (group[kept]->get_id() != m.id)
              local_copies.emplace_back(group[kept]->get_id(), m.id);
          }
          for (unsigned int c = 0; c < dim * dim; ++c)
            q[Layout::deformation_history + c] /= V;
          q[Layout::history_ice_saturation] /= V;
          q[Layout::temperature] /= V;
          if (enthalpy)
          {
            // The temperature of the summed energy; one more Newton step on top of the
            // inversion's 1e-13 brings it to round-off.
            const double phi = q[Layout::porosity], e = energy / V;
            double       T = enthalpy->temperature(e, phi, q[Layout::temperature]);
            T += (e - enthalpy->energy(T, phi)) / enthalpy->apparent_capacity(T, phi);
            q[Layout::temperature] = T;
          }
          m.cell      = cell;
          m.reference = grid.mapping.transform_real_to_unit_cell(cell, m.x);
          merged.push_back(std::move(m));
        }
      }
      renamed.clear();
      for (const auto &part : dealii::Utilities::MPI::all_gather(grid.comm, local_renamed))
        renamed.insert(renamed.end(), part.begin(), part.end());
      std::sort(renamed.begin(), renamed.end());
      for (const auto &part : dealii::Utilities::MPI::all_gather(grid.comm, local_copies))
        merge_from.insert(merge_from.end(), part.begin(), part.end());
      std::sort(merge_from.begin(), merge_from.end());
      rve_merges += dealii::Utilities::MPI::sum(local_rve_merges, grid.comm);
      largest_merge_jump =
          std::max(largest_merge_jump, dealii::Utilities::MPI::max(largest_jump, grid.comm));
      const unsigned long long n_merged =
          dealii::Utilities::MPI::sum(static_cast<unsigned long long>(removed.size()), grid.comm);
      if (n_merged == 0)
        return 0;
      {
        // Removed in the handler's order, as for the split.
        std::set<dealii::types::particle_index> ids;
        for (const auto &it : removed)
          ids.insert(it->get_id());
        removed.clear();
        for (auto it = handler.begin(); it != handler.end(); ++it)
          if (ids.count(it->get_id()))
            removed.push_back(it);
      }
      replace_points(handler, removed, merged);
      return n_merged - n_merged / n_children;
    }


    template class AdaptiveRefinement<2>;
  } // namespace mpm
} // namespace frost
