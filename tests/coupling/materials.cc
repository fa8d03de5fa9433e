// Several materials in one scene (issue 17, item 4): 'Material points/Material id' gives each
// point its material, and material k uses the k-th 'Material/Effective stress model'. A
// consolidating column whose top fifth is material 1 (a DEM RVE at each point) and the rest
// material 0 (linear thermo-elastic):
// - the RVE pool holds exactly the RVEs of the material-1 points, and those points start from their
//   RVE's stress, the others from 'Initial effective stress';
// - the material-0 points follow linear elasticity exactly: sigma' - sigma'_0 = lambda tr(eps) I +
//   2 G eps with eps their accumulated strain (1D compression: no rotation);
// - with every point of material 0, two models listed give bitwise the run of one model (the
//   batched dispatch changes no arithmetic).
#include <frost/mpm/point_data.h>

#include <deal.II/base/timer.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <frost_tests.h>
#include <iostream>
#include <map>
#include <sstream>

#include "scene_parts.h"

using namespace frost;

namespace
{
  constexpr int dim   = 2;
  using Layout        = mpm::PropertyLayout<dim>;
  const double lambda = 4.41e6, G = 9.56e6;
  const double sxx_0 = -100e3 * lambda / (lambda + 2 * G), syy_0 = -100e3;

  std::string
  number(const double v)
  {
    char text[40];
    std::snprintf(text, sizeof(text), "%.17g", v);
    return text;
  }

  std::string
  scene(const std::string &models, const std::string &material_id)
  {
    return "subsection Grid\n  set Upper corner = 0.02, 1\n  set Cells = 1, 50\nend\n"
           "subsection Material points\n  set Initial effective stress = " +
           number(sxx_0) + ", " + number(syy_0) + ", 0\n  set Material id = " + material_id +
           "\nend\n"
           "subsection Material\n  set Phase change = false\n  set Effective stress model = " +
           models +
           "\nend\n"
           "subsection DEM RVE\n  subsection Packing\n    set Number of grains = 60\n  end\nend\n"
           "subsection Mechanics\n  set Enabled = true\n"
           "  set Solid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0\n"
           "  set Traction = top: 0, -110e3\n  set Allow unstable time step = true\nend\n"
           "subsection Hydraulics\n  set Enabled = true\n  set Pore pressure = top: 0\n"
           "  set Liquid velocity = bottom: x = 0, y = 0; left: x = 0; right: x = 0\nend\n";
  }

  struct Result
  {
    std::map<unsigned long long, std::vector<double>> initial, final;
    std::string                                       record;
  };

  Result
  run(const std::string &models, const std::string &material_id, const unsigned int n_steps)
  {
    scene_parts::Scene<dim> parts(scene(models, material_id));
    auto                   &grid   = parts.grid;
    auto                   &points = parts.points;
    auto                   &hydro  = *parts.hydro;
    Result                  result;
    result.initial = scene_parts::point_state(points);
    mpm::ParticleGridWeights<dim> weights(grid);
    dealii::TimerOutput           timer(MPI_COMM_WORLD,
                              std::cout,
                              dealii::TimerOutput::never,
                              dealii::TimerOutput::wall_times);
    const mpm::PointData<double>  no_temperature;
    const double                  dt = 1e-4;
    for (unsigned int step = 0; step < n_steps; ++step)
    {
      weights.compute(points, mpm::ShapeFunctionType::gimp);
      hydro.step(points, weights, step * dt, dt, no_temperature, timer);
      points.particle_handler.sort_particles_into_subdomains_and_cells();
    }
    result.final = scene_parts::point_state(points);
    auto &all    = hydro.stress_models();
    for (unsigned int m = 0; m < all.n_models(); ++m)
      result.record += all[m].record_row();
    return result;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const unsigned int                       n_steps = 20;

  // Mixed: the top fifth (y > 0.8) is material 1.
  const auto   mixed        = run("linear thermo-elastic, DEM RVE", "y > 0.8 ? 1 : 0", n_steps);
  unsigned int n_material   = 0;
  bool         starts_right = true;
  double       worst = 0, worst_shear = 0;
  for (const auto &[id, p] : mixed.final)
  {
    const auto &p0 = mixed.initial.at(id);
    if (p[Layout::material_id] == 1)
    {
      ++n_material;
      // The RVE's own (isotropic) stress, not the given anisotropic one.
      starts_right &= std::abs(p0[Layout::effective_stress] - sxx_0) > 1e3 &&
                      std::abs(p0[Layout::effective_stress] - p0[Layout::effective_stress + 1]) <
                          0.1 * std::abs(p0[Layout::effective_stress + 1]);
      continue;
    }
    starts_right &=
        p0[Layout::effective_stress] == sxx_0 && p0[Layout::effective_stress + 1] == syy_0;
    const double exx = p[Layout::strain], eyy = p[Layout::strain + 1], exy = p[Layout::strain + 2];
    const double tr          = exx + eyy;
    const double expected[3] = {sxx_0 + lambda * tr + 2 * G * exx,
                                syy_0 + lambda * tr + 2 * G * eyy,
                                2 * G * exy};
    // The normal components exactly; the shear one also carries the Jaumann rotation
    // w (s_yy - s_xx) of the small shear the RVE material passes on, a first-order term where the
    // normal components get 2 w s_xy only.
    for (unsigned int c = 0; c < 2; ++c)
      worst = std::max(worst,
                       std::abs(p[Layout::effective_stress + c] - expected[c]) / std::abs(syy_0));
    worst_shear =
        std::max(worst_shear,
                 std::abs(p[Layout::effective_stress + 2] - expected[2]) / std::abs(syy_0));
  }
  // The pool's record: rves,failed,... (the first model, linear thermo-elastic, keeps none).
  const unsigned long long n_rves = std::stoull(mixed.record.substr(0, mixed.record.find(',')));
  std::cout << "material-1 points: " << n_material << ", RVEs in the pool: " << n_rves << std::endl;
  frost_tests::check(n_material == 40 && n_rves == n_material,
                     "the pool holds the RVEs of the 40 material-1 points, and no others");
  frost_tests::check(starts_right,
                     "material-1 points start from their RVE's stress, material-0 points from "
                     "'Initial effective stress'");
  frost_tests::check(worst < 1e-12,
                     "material-0 points follow linear elasticity: normal stresses within 1e-12 "
                     "of |sigma'_yy,0|");
  frost_tests::check(worst_shear < 1e-6,
                     "material-0 points follow linear elasticity: the shear stress within 1e-6 "
                     "of |sigma'_yy,0| (the rotation of the objective rate)");

  // All points of material 0: two models listed, or one.
  const auto   one    = run("linear thermo-elastic", "0", n_steps);
  const auto   two    = run("linear thermo-elastic, DEM RVE", "0", n_steps);
  unsigned int differ = one.final.size() == two.final.size() ? 0 : 1;
  for (const auto &[id, p] : one.final)
    for (std::size_t k = 0; k < p.size(); ++k)
      differ += std::memcmp(&p[k], &two.final.at(id)[k], sizeof(double)) != 0;
  frost_tests::check(differ == 0 && two.record.rfind("0,", 0) == 0,
                     "with every point of material 0 the two-model scene is bitwise the "
                     "one-model scene, and its pool holds no RVE");
  return frost_tests::finish();
}
