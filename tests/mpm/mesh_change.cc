// The mesh-change path (BackgroundGrid::on_mesh_changed and its mesh_changed signal): everything
// cached on the grid (the weights, the heat step's fixed-temperature nodes, the boundary node
// lists, the drained-node pressures, the pressure equation's pattern and AMG) is rebuilt from the
// grid. Called between two steps, once as it is and once after the nodes were renumbered (reverse
// Cuthill-McKee), the run must stay bitwise the same as a run without the call. Any cache left
// stale holds node indices of the old numbering and changes the run (or stops it).
//
// The scene: a coupled THM column (case 3 of the 1D consolidation, two columns of cells, FLIP
// pore-pressure transfer so that the drained-node memory matters) heated from its top. The
// reference run drops the AMG hierarchy at the same step, since the rebuilt pressure equation
// builds a new one.
#include <frost/mpm/point_data.h>

#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_renumbering.h>

#include <cstring>
#include <frost_tests.h>
#include <iostream>
#include <map>
#include <sstream>

#include "scene_parts.h"

using namespace frost;

namespace
{
  constexpr int dim = 2;

  const char *scene_text = R"(
subsection Grid
  set Lower corner = 0, 0
  set Upper corner = 0.04, 1
  set Cells        = 2, 25
end
subsection Material points
  set Points per cell direction = 2
  set Initial temperature       = 0
  set Initial effective stress  = -100e3, -100e3, 0
end
subsection Material
  set Porosity               = 0.1647
  set Phase change           = false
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
  set Pressure transfer = FLIP
end
subsection Heat transfer
  set Enabled           = true
  set Fixed temperature = top: 50
end
)";

  enum class Change
  {
    none,      ///< the reference: only the AMG hierarchy is dropped
    as_is,     ///< on_mesh_changed() on the unchanged mesh
    renumbered ///< the nodes renumbered, then on_mesh_changed()
  };

  /// Every property of every point, by id, after @p n_steps steps with the change after
  /// @p change_step steps.
  std::map<unsigned long long, std::vector<double>>
  run(const Change change, const unsigned int n_steps, const unsigned int change_step)
  {
    scene_parts::Scene<dim>       scene(scene_text);
    auto                         &grid   = scene.grid;
    auto                         &points = scene.points;
    auto                         &heat   = *scene.heat;
    auto                         &hydro  = *scene.hydro;
    mpm::ParticleGridWeights<dim> weights(grid);
    dealii::TimerOutput           timer(MPI_COMM_WORLD,
                              std::cout,
                              dealii::TimerOutput::never,
                              dealii::TimerOutput::wall_times);
    using Layout              = mpm::PropertyLayout<dim>;
    const double           dt = 1e-4;
    mpm::PointData<double> dT;
    for (unsigned int step = 0; step < n_steps; ++step)
    {
      if (step == change_step)
      {
        if (change == Change::none)
          hydro.reset_preconditioner();
        else
        {
          if (change == Change::renumbered)
            dealii::DoFRenumbering::Cuthill_McKee(grid.dof_handler, true);
          grid.on_mesh_changed(/*distribute_dofs=*/false);
        }
      }
      weights.compute(points, mpm::ShapeFunctionType::gimp);
      dT.reinit(weights);
      mpm::for_each_point(points,
                          weights,
                          [&](const unsigned int p, const auto &particle)
                          { dT[p] = particle.get_properties()[Layout::temperature]; });
      heat.step(points, weights, step * dt, dt);
      mpm::for_each_point(points,
                          weights,
                          [&](const unsigned int p, const auto &particle)
                          { dT[p] = particle.get_properties()[Layout::temperature] - dT[p]; });
      hydro.step(points, weights, step * dt, dt, dT, timer);
      points.particle_handler.sort_particles_into_subdomains_and_cells();
    }
    return scene_parts::point_state(points);
  }

  /// The number of values that differ in their bits, and the largest difference.
  std::pair<unsigned int, double>
  compare(const std::map<unsigned long long, std::vector<double>> &a,
          const std::map<unsigned long long, std::vector<double>> &b)
  {
    unsigned int differ = a.size() == b.size() ? 0 : 1;
    double       most   = 0;
    for (const auto &[id, values] : a)
    {
      const auto other = b.find(id);
      if (other == b.end() || other->second.size() != values.size())
      {
        ++differ;
        continue;
      }
      for (std::size_t k = 0; k < values.size(); ++k)
        if (std::memcmp(&values[k], &other->second[k], sizeof(double)) != 0)
        {
          ++differ;
          most = std::max(most, std::abs(values[k] - other->second[k]));
        }
    }
    return {differ, most};
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int                       n_steps = 40, change_step = 20;
  const auto                               reference = run(Change::none, n_steps, change_step);
  const auto                               as_is     = run(Change::as_is, n_steps, change_step);
  const auto renumbered = run(Change::renumbered, n_steps, change_step);
  // The heat reached the points and the load compressed the column: the run is not trivial.
  double max_T = 0, max_p = 0;
  for (const auto &[id, s] : reference)
  {
    max_T = std::max(max_T, s[mpm::PropertyLayout<dim>::temperature]);
    max_p = std::max(max_p, s[mpm::PropertyLayout<dim>::pore_pressure]);
  }
  frost_tests::check(max_T > 1 && max_p > 1e3,
                     "the run heats and loads the column (largest T " + frost_tests::sig(max_T, 3) +
                         " C, p " + frost_tests::sig(max_p, 3) + " Pa)");
  for (const auto &[name, result] :
       {std::make_pair("on_mesh_changed() on the same mesh", compare(reference, as_is)),
        std::make_pair("on_mesh_changed() after the nodes were renumbered",
                       compare(reference, renumbered))})
    frost_tests::check(result.first == 0,
                       std::string(name) + ": the run is bitwise the same (" +
                           std::to_string(result.first) + " values differ, by up to " +
                           frost_tests::sig(result.second, 3) + ")");
  return frost_tests::finish();
}
