// Adaptive refinement during a run (issue 19): a saturated column frozen from its top, with heat,
// phase change, mechanics and hydraulics on, and a grid that refines at the front (S_c band) and
// where the temperature changes fast, and in a window that moves down through the unfrozen soil
// (a region expression of t), and coarsens behind them. Every 10 steps the grid adapts:
// the forest refines, coarsens and repartitions, the ParticleHandler carries the points and the
// points of refined cells are split.
//
// Checked at every adaptation: the points' solid, liquid and grain mass, volume, momentum and
// energy (heat content with latent heat) are those before it to round-off (relative 1e-13); no
// point is larger than its cell's target; the grid really changed. Printed at the end: the
// numbers of cells and points and a hash of every point's bits in the order of their positions.
// The run is made three times: without merging, with 'Merge points' (the points of coarsened
// cells merged 2^dim into one), and with merging of points marked as having RVEs: each merged
// point must then go on with the stress (and RVE) of its group's point nearest the group's mean.
// Both hashes were also the same on 4 ranks (by hand) once the hanging-node constraints were made
// consistent between the ranks; before, they differed from step 121 (without merging) and 191
// (with), on 4 and 2 ranks. The mpirun=1 and mpirun=2 outputs are the same file: the adapted grid
// and the run do not depend on the ranks (the flags are smoothed with the ghost cells' owners'
// flags, the weights summed in an order of the nodes' positions; break either and the hashes
// differ).
#include <frost/coupling/mpi_exchange.h>
#include <frost/mpm/adaptive_refinement.h>
#include <frost/mpm/point_data.h>

#include <deal.II/base/timer.h>

#include <algorithm>
#include <cstring>
#include <frost_tests.h>
#include <iostream>
#include <limits>
#include <map>

#include "scene_parts.h"

using namespace frost;

namespace
{
  constexpr int dim = 2;

  const char *scene_text = R"(
subsection Grid
  set Lower corner = 0, 0
  set Upper corner = 0.4, 1
  set Cells        = 4, 10
  subsection Adaptive refinement
    set Indicators           = ice saturation band, temperature gradient, region
    set Ice saturation band  = 0.02, 0.98
    set Temperature gradient = 50
    set Region               = abs(y - (0.6 - 30 * t)) < 0.1
    set Minimum level        = 0
    set Maximum level        = 2
    set Interval             = 10
  end
end
subsection Material points
  set Points per cell direction = 2
  set Initial temperature       = 0.5
  set Initial effective stress  = -100e3, -100e3, 0
end
subsection Material
  set Porosity               = 0.3
  set Phase change           = true
  set Grain conductivity     = 2.4e6
  set Water conductivity     = 0.6e6
  set Ice conductivity       = 2.2e6
end
subsection Mechanics
  set Enabled        = true
  set Solid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0
  set Traction       = top: 0, -110e3
end
subsection Hydraulics
  set Enabled           = true
  set Pore pressure     = top: 0
  set Liquid velocity   = bottom: x = 0, y = 0; left: x = 0; right: x = 0
end
subsection Heat transfer
  set Enabled           = true
  set Fixed temperature = top: -10
end
)";

  using Layout = mpm::PropertyLayout<dim>;

  /// The sums an adaptation must keep.
  struct Sums
  {
    double solid = 0, liquid = 0, grains = 0, volume = 0, energy = 0;
    double momentum[dim] = {};
  };

  Sums
  sums(const scene_parts::Scene<dim> &scene)
  {
    Sums s;
    for (const auto &particle : scene.points.particle_handler)
    {
      const auto p = particle.get_properties();
      s.solid += p[Layout::solid_mass];
      s.liquid += p[Layout::liquid_mass];
      s.grains += (1 - p[Layout::porosity]) * p[Layout::volume];
      s.volume += p[Layout::volume];
      for (unsigned int d = 0; d < dim; ++d)
        s.momentum[d] += p[Layout::solid_mass] * p[Layout::solid_velocity + d] +
                         p[Layout::liquid_mass] * p[Layout::liquid_velocity + d];
    }
    using dealii::Utilities::MPI::sum;
    for (double *v : {&s.solid, &s.liquid, &s.grains, &s.volume, &s.momentum[0], &s.momentum[1]})
      *v = sum(*v, MPI_COMM_WORLD);
    s.energy = scene.heat->energy(scene.points);
    return s;
  }

  /// The largest relative change of a kept sum (momentum relative to the mass times the largest
  /// speed scale, 1 m/s being far above the column's).
  double
  change(const Sums &a, const Sums &b)
  {
    const auto rel  = [](double x, double y) { return std::abs(x - y) / std::abs(x); };
    double     most = std::max({rel(a.solid, b.solid),
                                rel(a.liquid, b.liquid),
                                rel(a.grains, b.grains),
                                rel(a.volume, b.volume),
                                rel(a.energy, b.energy)});
    for (unsigned int d = 0; d < dim; ++d)
      most = std::max(most, std::abs(a.momentum[d] - b.momentum[d]) / (a.solid + a.liquid));
    return most;
  }

  /// FNV-1a over the bits of every point (location, properties) in the order of the locations.
  /// The ids are left out: they count the cells in the partition's order (MaterialPoints), so
  /// they differ between 1 and 2 ranks while the points do not.
  unsigned long long
  state_hash(const mpm::MaterialPoints<dim> &points)
  {
    std::vector<double> local;
    for (const auto &particle : points.particle_handler)
    {
      for (unsigned int d = 0; d < dim; ++d)
        local.push_back(particle.get_location()[d]);
      for (const double v : particle.get_properties())
        local.push_back(v);
    }
    const auto                  all    = dealii::Utilities::MPI::gather(MPI_COMM_WORLD, local, 0);
    const std::size_t           stride = dim + Layout::n_properties;
    std::vector<const double *> rows;
    for (const auto &part : all)
      for (std::size_t k = 0; k < part.size(); k += stride)
        rows.push_back(&part[k]);
    std::sort(rows.begin(),
              rows.end(),
              [](const double *a, const double *b)
              { return std::lexicographical_compare(a, a + dim, b, b + dim); });
    unsigned long long h = 1469598103934665603ull;
    for (const double *row : rows)
    {
      const auto *bytes = reinterpret_cast<const unsigned char *>(row);
      for (std::size_t k = 0; k < stride * sizeof(double); ++k)
        h = (h ^ bytes[k]) * 1099511628211ull;
    }
    return h;
  }
} // namespace


namespace
{
  /// Every point's id with its volume and effective stress (all ranks, sorted by id).
  struct IdStress
  {
    unsigned long long id;
    double             volume, stress[Layout::n_sym];
  };

  std::vector<IdStress>
  all_stresses(const mpm::MaterialPoints<dim> &points)
  {
    std::vector<IdStress> local;
    for (const auto &particle : points.particle_handler)
    {
      IdStress r{particle.get_id(), particle.get_properties()[Layout::volume], {}};
      for (unsigned int c = 0; c < Layout::n_sym; ++c)
        r.stress[c] = particle.get_properties()[Layout::effective_stress + c];
      local.push_back(r);
    }
    auto all = coupling::all_gather_concatenated(MPI_COMM_WORLD, local);
    std::sort(all.begin(),
              all.end(),
              [](const IdStress &a, const IdStress &b) { return a.id < b.id; });
    return all;
  }

  /// Checks the merges of the last adaptation of points with RVEs: each merged point goes on
  /// with the stress of the point of its group nearest (Frobenius) the group's volume mean, and
  /// merge_from names that point where it is not the merged point's own id. Returns the number
  /// of merges that break it.
  unsigned int
  wrong_rve_merges(const std::vector<IdStress>        &before,
                   const std::vector<IdStress>        &after,
                   const mpm::AdaptiveRefinement<dim> &adaptive)
  {
    const auto find = [](const std::vector<IdStress> &rows, const unsigned long long id)
    {
      const auto it =
          std::lower_bound(rows.begin(),
                           rows.end(),
                           id,
                           [](const IdStress &r, unsigned long long i) { return r.id < i; });
      return it != rows.end() && it->id == id ? &*it : nullptr;
    };
    std::map<unsigned long long, std::vector<unsigned long long>> groups;
    for (const auto &[id, into] : adaptive.renamed)
      groups[into].push_back(id);
    unsigned int wrong = 0;
    for (auto &[into, members] : groups)
    {
      members.push_back(into);
      double mean[Layout::n_sym] = {}, V = 0;
      for (const auto id : members)
      {
        const IdStress *r = find(before, id);
        V += r->volume;
        for (unsigned int c = 0; c < Layout::n_sym; ++c)
          mean[c] += r->volume * r->stress[c];
      }
      std::vector<double> d(members.size(), 0.0);
      for (std::size_t g = 0; g < members.size(); ++g)
      {
        const IdStress *r = find(before, members[g]);
        for (unsigned int c = 0; c < Layout::n_sym; ++c)
          d[g] += (c < dim ? 1.0 : 2.0) * std::pow(r->stress[c] - mean[c] / V, 2);
      }
      const double    best   = *std::min_element(d.begin(), d.end());
      const IdStress *merged = find(after, into);
      // The point kept: one nearest the mean (among points equally near, any).
      bool found = false;
      for (std::size_t g = 0; g < members.size() && merged != nullptr; ++g)
      {
        const IdStress *r  = find(before, members[g]);
        bool            ok = d[g] <= best * (1 + 1e-12);
        for (unsigned int c = 0; ok && c < Layout::n_sym; ++c)
          ok = merged->stress[c] == r->stress[c];
        found |= ok && (members[g] == into || std::binary_search(adaptive.merge_from.begin(),
                                                                 adaptive.merge_from.end(),
                                                                 std::make_pair(members[g], into)));
      }
      wrong += found ? 0 : 1;
    }
    return wrong;
  }


  /// The run, with or without merging (@p rves: every point marked as having an RVE); prints
  /// on rank 0.
  void
  run(const bool merge, const bool rves = false)
  {
    // 'Merge points' through the parameter file, as a scene reads it.
    scene_parts::Scene<dim> scene(std::string(scene_text) +
                                  (merge ? "subsection Grid\n  subsection Adaptive refinement\n"
                                           "    set Merge points = true\n  end\nend\n"
                                         : ""));
    auto                   &grid   = scene.grid;
    auto                   &points = scene.points;
    if (rves)
      for (auto &particle : points.particle_handler)
        particle.get_properties()[Layout::rve] = 1;
    auto                         P = scene.parameters.grid.adaptive;
    mpm::AdaptiveRefinement<dim> adaptive(grid, points, P, 2);
    adaptive.set_material(scene.parameters.material);
    mpm::ParticleGridWeights<dim> weights(grid);
    dealii::TimerOutput           timer(MPI_COMM_WORLD,
                              std::cout,
                              dealii::TimerOutput::never,
                              dealii::TimerOutput::wall_times);
    const double                  dt = 5e-5;
    mpm::PointData<double>        dT;
    double                        worst   = 0;
    unsigned long long            refined = 0, coarsened = 0, split = 0, merged = 0, oversized = 0;
    unsigned int                  changes = 0, finest = 0, wrong = 0;
    const auto                    cells_0 = grid.triangulation.n_global_active_cells();
    for (unsigned int step = 1; step <= 200; ++step)
    {
      weights.compute(points, mpm::ShapeFunctionType::gimp);
      dT.reinit(weights);
      mpm::for_each_point(points,
                          weights,
                          [&](const unsigned int p, const auto &particle)
                          { dT[p] = particle.get_properties()[Layout::temperature]; });
      scene.heat->step(points, weights, step * dt, dt);
      mpm::for_each_point(points,
                          weights,
                          [&](const unsigned int p, const auto &particle)
                          { dT[p] = particle.get_properties()[Layout::temperature] - dT[p]; });
      scene.hydro->step(points, weights, step * dt, dt, dT, timer);
      points.particle_handler.sort_particles_into_subdomains_and_cells();
      if (adaptive.due(step))
      {
        const Sums before   = sums(scene);
        const auto stresses = rves ? all_stresses(points) : std::vector<IdStress>();
        if (adaptive.adapt(step * dt))
          ++changes;
        worst = std::max(worst, change(before, sums(scene)));
        if (rves)
          wrong += wrong_rve_merges(stresses, all_stresses(points), adaptive);
        refined += adaptive.statistics().refined;
        coarsened += adaptive.statistics().coarsened;
        split += adaptive.statistics().split;
        merged += adaptive.statistics().merged;
        finest = std::max(finest, grid.triangulation.n_global_levels() - 1);
        for (const auto &particle : points.particle_handler)
          for (unsigned int d = 0; d < dim; ++d)
            oversized +=
                particle.get_properties()[Layout::domain_half_length + d] >
                std::sqrt(2.0) * 0.5 * particle.get_surrounding_cell()->extent_in_direction(d) / 2;
      }
    }
    oversized             = dealii::Utilities::MPI::sum(oversized, MPI_COMM_WORLD);
    const auto hash_value = state_hash(points); // collective
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      return;
    const std::string with = rves    ? "with merging, points with RVEs: "
                             : merge ? "with merging: "
                                     : "without merging: ";
    frost_tests::check(changes >= 3 && refined > 0 && coarsened > 0 && split > 0 &&
                           (merged > 0) == merge && finest == P.maximum_level,
                       with + "the grid adapted " + std::to_string(changes) +
                           " times, refining and coarsening, down to level " +
                           std::to_string(finest) + ", and points were split" +
                           (merge ? " and merged" : ""));
    frost_tests::check(worst < 1e-13,
                       with +
                           "each adaptation keeps mass, grain mass, volume, momentum and energy "
                           "(largest relative change " +
                           std::string(worst < 1e-13 ? "below 1e-13" : frost_tests::sig(worst, 3)) +
                           ")");
    frost_tests::check(oversized == 0,
                       with + "after each adaptation no point exceeds its cell's target");
    if (rves)
    {
      frost_tests::check(adaptive.rve_merges > 0 && wrong == 0,
                         with + "each merged point goes on with the stress of its group's point "
                                "nearest the group's mean stress, whose RVE it keeps");
      std::cout << with << adaptive.rve_merges
                << " merges, largest distance of the kept stress from the mean "
                << frost_tests::sig(adaptive.largest_merge_jump, 3) << " of the mean" << std::endl;
    }
    std::cout << with << "cells " << cells_0 << " -> " << grid.triangulation.n_global_active_cells()
              << ", points " << points.n_global_points() << ", refined " << refined
              << ", coarsened " << coarsened << ", split " << split << ", merged " << merged
              << std::endl;
    char hash[40];
    std::snprintf(hash, sizeof(hash), "%016llx", hash_value);
    std::cout << with << "state hash " << hash << std::endl;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  run(false);
  run(true);
  run(true, true);
  return frost_tests::finish();
}
