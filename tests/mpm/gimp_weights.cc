// GIMP weights (Eq. 21) on a grid with hanging nodes, and standard MPM weights: partition of unity
// (mass is conserved by every transfer), zero gradient sum (a uniform stress exerts no net force),
// linear reproduction sum_I S_Ip x_I = x_p and sum_I x_I (x) grad S_Ip = I (momentum and
// velocity gradients are consistent), also for points whose domain crosses cells and for points
// at the boundary; and a GIMP value against the closed form of the 1D uniform grid.
#include <frost/mpm/background_grid.h>
#include <frost/mpm/grid_parameters.h>
#include <frost/mpm/material_points.h>
#include <frost/mpm/shape_functions.h>
#include <frost/physics/material_parameters.h>

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>

#include <cmath>
#include <frost_tests.h>
#include <set>

using namespace frost;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using Layout = mpm::PropertyLayout<2>;

  mpm::GridParameters<2> grid_parameters;
  grid_parameters.lower = dealii::Point<2>(0, 0);
  grid_parameters.upper = dealii::Point<2>(1, 1);
  grid_parameters.cells = {4, 4};
  mpm::BackgroundGrid<2> grid(MPI_COMM_WORLD);
  grid.create(grid_parameters);
  // Refine the cells of the lower left quarter: hanging nodes on their outer edges.
  for (const auto &cell : grid.triangulation.active_cell_iterators())
    if (cell->center()[0] < 0.5 && cell->center()[1] < 0.5)
      cell->set_refine_flag();
  grid.triangulation.execute_coarsening_and_refinement();
  grid.on_mesh_changed();
  frost_tests::check(grid.constraints.n_constraints() > 0, "the grid has hanging nodes");

  mpm::MaterialPointParameters point_parameters;
  point_parameters.points_per_direction = 2;
  physics::MaterialParameters material;
  mpm::MaterialPoints<2>      points(grid);
  points.generate(point_parameters, material);

  // Shift every point by a fixed offset so that domains straddle cell faces, the hanging edges
  // and, near x = 0 and y = 0, the grid's boundary.
  for (auto &p : points.particle_handler)
  {
    dealii::Point<2> x = p.get_location();
    x[0]               = std::max(0.01, x[0] - 0.05);
    x[1]               = std::max(0.01, x[1] - 0.04);
    p.set_location(x);
  }
  points.particle_handler.sort_particles_into_subdomains_and_cells();

  for (const auto type : {mpm::ShapeFunctionType::gimp, mpm::ShapeFunctionType::standard})
  {
    mpm::ParticleGridWeights<2> weights(grid);
    weights.compute(points, type);
    const std::string label = type == mpm::ShapeFunctionType::gimp ? "GIMP" : "standard";
    double            unity = 0, gradient_sum = 0, position = 0, jacobian = 0;
    unsigned int      crossing = 0, p = 0, constrained = 0;
    for (const auto &particle : points.particle_handler)
    {
      double                 sum = 0;
      dealii::Tensor<1, 2>   grad_sum, x_sum;
      dealii::Tensor<2, 2>   J;
      std::set<unsigned int> owners;
      for (unsigned int e = weights.begin(p); e < weights.end(p); ++e)
      {
        sum += weights.value[e];
        grad_sum += weights.gradient[e];
        x_sum += weights.value[e] * (weights.position(weights.node[e]) - dealii::Point<2>());
        J += dealii::outer_product(weights.position(weights.node[e]) - dealii::Point<2>(),
                                   weights.gradient[e]);
        constrained += grid.constraints.is_constrained(weights.node[e]);
      }
      crossing += (weights.end(p) - weights.begin(p)) > 4;
      unity        = std::max(unity, std::abs(sum - 1));
      gradient_sum = std::max(gradient_sum, grad_sum.norm());
      // Away from the boundary the domain is whole and its centroid is the point.
      const auto x = particle.get_location();
      const auto l = dealii::Point<2>(particle.get_properties()[Layout::domain_half_length],
                                      particle.get_properties()[Layout::domain_half_length + 1]);
      if (type == mpm::ShapeFunctionType::standard || (x[0] > l[0] && x[1] > l[1]))
      {
        position = std::max(position, (x_sum - (x - dealii::Point<2>())).norm());
        jacobian = std::max(jacobian, (J - dealii::unit_symmetric_tensor<2>()).norm());
      }
      ++p;
    }
    std::cout << label << ": " << p << " points" << std::endl;
    frost_tests::check(unity < 1e-13, label + ": sum_I S_Ip = 1");
    frost_tests::check(gradient_sum < 1e-11, label + ": sum_I grad S_Ip = 0");
    frost_tests::check(position < 1e-13, label + ": sum_I S_Ip x_I = x_p");
    frost_tests::check(jacobian < 1e-12, label + ": sum_I x_I (x) grad S_Ip = I");
    frost_tests::check(constrained == 0, label + ": no entry on a hanging node");
    if (type == mpm::ShapeFunctionType::gimp)
      frost_tests::check(crossing > 0, "GIMP: some domains cross cells and touch more nodes");
    else
      frost_tests::check(crossing == 0, "standard: every point touches the 4 nodes of its cell");
  }

  // 1D closed form (Bardenhagen and Kober 2004): a point at distance d < l_p from a node of a
  // uniform grid of spacing h has S = 1 - (d^2 + l_p^2) / (2 h l_p) in each direction. Here the
  // first point of a uniform 4 x 4 grid (h = 0.25, l_p = h / 4) moved next to the node (0.25,
  // 0.25).
  {
    mpm::BackgroundGrid<2> uniform(MPI_COMM_WORLD);
    uniform.create(grid_parameters);
    mpm::MaterialPoints<2> single(uniform);
    single.generate(point_parameters, material);
    const dealii::Point<2> target(0.25 - 0.01, 0.25 - 0.02), node(0.25, 0.25);
    for (auto &p : single.particle_handler)
      if (p.get_id() == 0)
        p.set_location(target);
    single.particle_handler.sort_particles_into_subdomains_and_cells();
    mpm::ParticleGridWeights<2> weights(uniform);
    weights.compute(single, mpm::ShapeFunctionType::gimp);
    unsigned int p = 0, found = 0;
    for (const auto &particle : single.particle_handler)
    {
      if (particle.get_id() == 0)
        for (unsigned int e = weights.begin(p); e < weights.end(p); ++e)
          if (weights.position(weights.node[e]).distance(node) < 1e-12)
          {
            const double h = 0.25, l = h / 4;
            auto         S = [&](double d) { return 1 - (d * d + l * l) / (2 * h * l); };
            found += frost_tests::check_close("GIMP weight at a node, against the closed form",
                                              weights.value[e],
                                              S(0.01) * S(0.02),
                                              1e-12);
          }
      ++p;
    }
    frost_tests::check(found == 1, "the closed-form case was evaluated");
  }
  return frost_tests::finish();
}
