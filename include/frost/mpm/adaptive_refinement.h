#pragma once

#include <frost/base/expression.h>
#include <frost/mpm/adaptive_refinement_parameters.h>
#include <frost/mpm/background_grid.h>
#include <frost/mpm/material_points.h>
#include <frost/physics/enthalpy.h>

#include <boost/signals2/connection.hpp>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace frost
{
  namespace mpm
  {
    /**
     * Adaptive refinement of the background grid during a run (subsection "Grid/Adaptive
     * refinement"), the deal.II way: the cells are flagged from the points in them, the p4est
     * forest refines, coarsens and repartitions with cell weights that count the points, the
     * ParticleHandler carries the points to their new cells and ranks, and the grid's
     * mesh-change path rebuilds everything cached on it. The points of a refined cell are then
     * split so that every cell keeps its points per direction.
     *
     * The flags of a cell depend only on the points in it, the forest's refinement is
     * deterministic and the split points' ids are numbered in the order of their parents' ids:
     * the adapted grid and the points do not depend on the number of ranks.
     */
    template <int dim>
    class AdaptiveRefinement
    {
      using Tria = dealii::parallel::distributed::Triangulation<dim>;

    public:
      /// What one adaptation did (global counts).
      struct Statistics
      {
        unsigned long long refined = 0, coarsened = 0, split = 0, merged = 0;
        unsigned long long cells = 0, points = 0;
      };

      /**
       * @p points_per_direction is 'Material points/Points per cell direction', the target of
       * the split. Connects the points' cell weights to the forest's repartitioning.
       */
      AdaptiveRefinement(BackgroundGrid<dim>                &grid,
                         MaterialPoints<dim>                &points,
                         const AdaptiveRefinementParameters &parameters,
                         unsigned int                        points_per_direction);

      ~AdaptiveRefinement();

      /// Whether the grid adapts after step @p step (counted from the start of the run).
      bool
      due(unsigned int step) const
      {
        return parameters.enabled() && step % parameters.interval == 0;
      }

      /**
       * Flags the locally owned cells by the indicators at @p time (@p pinned_only: only the
       * pinned cells below the maximum level, for refinement). Returns the global numbers of
       * cells flagged for refinement and coarsening (collective).
       */
      std::pair<unsigned long long, unsigned long long>
      flag_cells(double time, bool pinned_only = false);

      /// A cell for which @p pinned is true is kept at the maximum level, whatever the
      /// indicators (with 'Refine at fixed temperatures': the cells at a fixed temperature).
      void
      pin(std::function<bool(const typename dealii::Triangulation<dim>::active_cell_iterator &)>
              pinned);

      /**
       * pin() the cells that will hold a node at a fixed temperature once they are at the
       * maximum level: @p fixed_temperature is 'Heat transfer/Fixed temperature'. The nodes of a
       * cell's descendants at that level are tested, with the tolerance HeatTransfer gives the
       * finest cells. Testing the cell's own vertices with its own size would pin a coarse cell
       * that a segment's end passes within half a cell of, whose children would then not be
       * pinned and coarsen again: the grid would oscillate every other adaptation.
       */
      void
      pin_fixed_temperatures(const std::string &fixed_temperature);

      /**
       * The material whose energy e(T, phi) a merged point keeps (Eq. 7 with Eq. 3, latent heat
       * included): its temperature is the one whose energy is the sum of the merged points'.
       * Without it a merged point takes the volume-weighted mean temperature.
       */
      void
      set_material(const physics::MaterialParameters &material);

      /// Whether some pinned cell is below the maximum level (collective).
      bool
      pinned_below_maximum() const;

      /**
       * The grid before the first step: 'Initial cycles' adaptations by all indicators, then as
       * many more as the pinned cells need to reach the maximum level, each followed by
       * @p generate (the points made anew on the adapted grid). Collective.
       */
      void
      adapt_initial_grid(double time, const std::function<void()> &generate);

      /**
       * Smooths the flags (complete families, 2:1 balance) with the ghost cells' flags those of
       * their owners, until no rank changes a flag: the forest then adapts as on one rank.
       * Collective.
       */
      void
      prepare_flags();

      /**
       * Flags, then (if anything is flagged) refines, coarsens and repartitions, carries the
       * points, calls BackgroundGrid::on_mesh_changed() and splits the points of the refined
       * cells. Collective. Returns true if the mesh changed.
       */
      bool
      adapt(double time);

      /**
       * Balances the forest by the points its cells hold now (the weights of adapt()) and
       * carries the points to their cells' new owners, then calls
       * BackgroundGrid::on_mesh_changed(). p4est partitions a forest with given weights the
       * same way whatever its previous partition: a checkpoint calls this before it saves the
       * forest and a restart after it loaded it (deal.II's load() partitions by cell count), so
       * that both runs continue on the same partition. Collective.
       */
      void
      repartition();

      /// Saves the forest with the points attached to its cells to @p file (and the files
      /// deal.II adds to that name) with the triangulation's own save(). Collective.
      void
      save(const std::string &file) const;

      /**
       * After BackgroundGrid::create() loaded a forest saved by save(): replaces the points by
       * those saved with it, then repartitions as the saving run did. Collective.
       */
      void
      load_points();

      /// The last adaptation's figures.
      const Statistics &
      statistics() const
      {
        return last;
      }

      /// Total adaptations that changed the mesh.
      unsigned int n_adaptations = 0;

      /// The ids merged away by the last adaptation, each with the id of the point it went into
      /// (the same on every rank, sorted): probes that followed them follow the merged point.
      std::vector<std::pair<dealii::types::particle_index, dealii::types::particle_index>> renamed;

      /**
       * The points the last adaptation made by splitting, each as (source, child): the id of
       * the point before the adaptation whose state the child copies (through repeated splits,
       * the first parent), and the child's id. The same on every rank, sorted by child; child 0
       * of a split keeps its parent's id and is not listed. The stress models copy their
       * per-point state along it (physics::StressModels::copy_states()).
       */
      std::vector<std::pair<unsigned long long, unsigned long long>> split_from;

      /**
       * The merges of the last adaptation whose points had RVEs, as (kept, merged): the merged
       * point (the id of the group's smallest) goes on with the RVE of the point @p kept (the
       * one nearest the group's mean stress); listed where the two differ. The same on every
       * rank, sorted. The RVEs of the other points of the group (the first ids of renamed) go.
       */
      std::vector<std::pair<unsigned long long, unsigned long long>> merge_from;

      /// Groups of points with RVEs merged since the start of this run, and the largest
      /// distance of a kept RVE's stress from its group's mean, relative to the mean.
      unsigned long long rve_merges         = 0;
      double             largest_merge_jump = 0;

      /// The largest numbers of cells and points after an adaptation (for the final report).
      unsigned long long most_cells = 0, most_points = 0;

    private:
      /**
       * Clears the coarsening flags of every locally owned family whose parent would meet a
       * cell two levels finer at a vertex. p4est balances the forest across corners as well as
       * faces, and refines such a parent again within the same adaptation: the grid is the same
       * afterwards, but the adaptation counted as a change and its points went through it (in
       * adaptive_medium.prm's preparation stage one family did so at every adaptation).
       */
      void
      keep_corner_balance();

      /// 'Level function' at the centre of @p cell; the first value that is not finite sets
      /// @p error (if it is empty) to a message naming the place.
      double
      least_level(const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
                  double                                                           time,
                  std::string                                                     &error) const;

      /// Splits every point whose domain is more than sqrt(2) times the target of its cell in
      /// some direction into 2^dim children; returns the global number of points split.
      unsigned long long
      split_points();

      /// Merges the points of each 1/k-th of a cell (per direction) into one where there are
      /// 2^dim of them, each smaller than the cell's target by more than sqrt(2) in every
      /// direction (after coarsening); returns the global number of points merged away.
      unsigned long long
      merge_points();

      BackgroundGrid<dim>                &grid;
      MaterialPoints<dim>                &points;
      const AdaptiveRefinementParameters &parameters;
      const unsigned int                  points_per_direction;
      std::unique_ptr<Expression<dim>>    region;
      std::unique_ptr<Expression<dim>>    level_function;
      std::function<bool(const typename dealii::Triangulation<dim>::active_cell_iterator &)> pinned;
      boost::signals2::connection        weight_connection;
      Statistics                         last;
      std::unique_ptr<physics::Enthalpy> enthalpy;
    };
  } // namespace mpm
} // namespace frost
