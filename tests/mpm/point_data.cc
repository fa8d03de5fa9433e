// Per-point data keyed by the weights' numbering (issue 17, item 3). Computing the weights numbers
// the points and stamps the numbering; a PointData array sized under one numbering is stale under
// the next, and for_each_point visits the points in the numbering's order. In Debug builds the
// misuse stops with an exception (point_data.debug.output): reading a stale array, reading past
// its end, and looping over points that were reordered since they were numbered. In Release the
// accessors are plain vector accesses (point_data.release.output checks the bookkeeping only).
#include <frost/mpm/background_grid.h>
#include <frost/mpm/grid_parameters.h>
#include <frost/mpm/material_point_parameters.h>
#include <frost/mpm/material_points.h>
#include <frost/mpm/point_data.h>
#include <frost/mpm/shape_functions.h>
#include <frost/physics/material_parameters.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <frost_tests.h>
#include <iostream>

using namespace frost;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  dealii::deal_II_exceptions::disable_abort_on_exception();
  constexpr int            dim = 2;
  mpm::GridParameters<dim> grid_parameters;
  grid_parameters.upper = dealii::Point<dim>(3, 2);
  grid_parameters.cells = {3, 2};
  mpm::BackgroundGrid<dim> grid(MPI_COMM_WORLD);
  grid.create(grid_parameters);
  mpm::MaterialPoints<dim>     points(grid);
  mpm::MaterialPointParameters point_parameters;
  physics::MaterialParameters  material;
  points.generate(point_parameters, material);
  mpm::ParticleGridWeights<dim> weights(grid);
  weights.compute(points, mpm::ShapeFunctionType::gimp);

  mpm::PointData<double> x;
  frost_tests::check(!x.is_current(), "an array never sized belongs to no numbering");
  x.reinit(weights);
  frost_tests::check(x.is_current() && x.size() == 24 && weights.n_points() == 24,
                     "sized with the weights: 24 entries for 24 points, current");
  unsigned int visited  = 0;
  bool         in_order = true;
  mpm::for_each_point(points,
                      weights,
                      [&](const unsigned int p, const auto &particle)
                      {
                        in_order &= p == visited && particle.get_id() == weights.id(p);
                        x[p] = particle.get_location()[0];
                        ++visited;
                      });
  frost_tests::check(visited == 24 && in_order,
                     "for_each_point visits every point once, in the numbering's order");
  const auto first_stamp = weights.stamp();
  weights.compute(points, mpm::ShapeFunctionType::gimp);
  frost_tests::check(weights.stamp() == first_stamp + 1 && !x.is_current(),
                     "recomputing the weights makes a new numbering: the array is stale");
  x.reinit(weights);
  frost_tests::check(x.is_current(), "sized again, it is current");

#ifdef DEBUG
  auto throws = [](const auto &f)
  {
    try
    {
      f();
    }
    catch (const dealii::ExceptionBase &)
    {
      return true;
    }
    return false;
  };
  mpm::PointData<double> stale;
  stale.reinit(weights);
  weights.compute(points, mpm::ShapeFunctionType::gimp);
  frost_tests::check(throws([&]() { return stale[0]; }),
                     "Debug: reading an array of an older numbering throws");
  x.reinit(weights);
  frost_tests::check(throws([&]() { return x[24]; }), "Debug: reading past the end throws");
  // Reverse the handler's order: remove and reinsert the first point.
  auto                             first = points.particle_handler.begin();
  const auto                       moved = *first;
  dealii::Particles::Particle<dim> copy(moved.get_location(),
                                        moved.get_reference_location(),
                                        moved.get_id());
  std::vector<double> properties(moved.get_properties().begin(), moved.get_properties().end());
  const auto          cell = moved.get_surrounding_cell();
  points.particle_handler.remove_particle(first);
  auto inserted = points.particle_handler.insert_particle(copy, cell);
  std::copy(properties.begin(), properties.end(), inserted->get_properties().begin());
  frost_tests::check(
      throws([&]() { mpm::for_each_point(points, weights, [](unsigned int, auto &) {}); }),
      "Debug: a loop over points reordered since they were numbered throws");
#endif
  return frost_tests::finish();
}
