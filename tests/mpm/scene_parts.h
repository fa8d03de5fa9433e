// The parts of an MPM scene built by hand from a parameter text, for tests that drive the steps
// themselves (mpm/mesh_change, coupling/materials): the parameter subsections, the grid, the points
// with their initial stresses, and the heat step and hydro-mechanics that the text switches on.
#pragma once

#include <frost/mpm/background_grid.h>
#include <frost/mpm/grid_parameters.h>
#include <frost/mpm/heat_transfer.h>
#include <frost/mpm/hydro_mechanics.h>
#include <frost/mpm/material_point_parameters.h>
#include <frost/mpm/material_points.h>
#include <frost/physics/dem_rve_parameters.h>
#include <frost/physics/material_parameters.h>
#include <frost/physics/stress_model_registry.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace scene_parts
{
  using namespace frost;

  template <int dim>
  struct Parameters
  {
    explicit Parameters(const std::string &text)
    {
      dealii::ParameterHandler prm;
      mpm::GridParameters<dim>::declare_parameters(prm);
      mpm::MaterialPointParameters::declare_parameters(prm);
      physics::MaterialParameters::declare_parameters(prm);
      mpm::ThermalParameters::declare_parameters(prm);
      mpm::MechanicsParameters<dim>::declare_parameters(prm);
      mpm::HydraulicParameters<dim>::declare_parameters(prm);
      physics::DemRveParameters::declare_parameters(prm);
      prm.parse_input_from_string(text);
      grid.parse_parameters(prm);
      points.parse_parameters(prm);
      material.parse_parameters(prm);
      thermal.parse_parameters(prm, dim);
      mechanics.parse_parameters(prm);
      hydraulics.parse_parameters(prm);
      rve.parse_parameters(prm);
    }

    mpm::GridParameters<dim>      grid;
    mpm::MaterialPointParameters  points;
    physics::MaterialParameters   material;
    mpm::ThermalParameters        thermal;
    mpm::MechanicsParameters<dim> mechanics;
    mpm::HydraulicParameters<dim> hydraulics;
    physics::DemRveParameters     rve;
  };

  /// Grid, points and physics of @p text on MPI_COMM_WORLD; the points start from their models'
  /// stresses.
  template <int dim>
  struct Scene
  {
    explicit Scene(const std::string &text)
        : parameters(text)
        , grid(MPI_COMM_WORLD)
        , points(grid)
    {
      grid.create(parameters.grid);
      points.generate(parameters.points, parameters.material);
      if (parameters.thermal.enabled)
        heat =
            std::make_unique<mpm::HeatTransfer<dim>>(grid, parameters.material, parameters.thermal);
      const physics::StressModelContext context{parameters.material,
                                                parameters.rve,
                                                MPI_COMM_WORLD,
                                                log};
      hydro = std::make_unique<mpm::HydroMechanics<dim>>(
          grid,
          parameters.material,
          parameters.mechanics,
          parameters.hydraulics,
          std::make_unique<physics::StressModels<dim>>(context));
      hydro->initialize_stresses(points);
    }

    Parameters<dim>                           parameters;
    std::ostringstream                        log;
    mpm::BackgroundGrid<dim>                  grid;
    mpm::MaterialPoints<dim>                  points;
    std::unique_ptr<mpm::HeatTransfer<dim>>   heat;
    std::unique_ptr<mpm::HydroMechanics<dim>> hydro;
  };

  /// Every property of every local point, then its location, by point id.
  template <int dim>
  std::map<unsigned long long, std::vector<double>>
  point_state(const mpm::MaterialPoints<dim> &points)
  {
    std::map<unsigned long long, std::vector<double>> state;
    for (const auto &particle : points.particle_handler)
    {
      auto &s = state[particle.get_id()];
      for (const double v : particle.get_properties())
        s.push_back(v);
      for (unsigned int d = 0; d < dim; ++d)
        s.push_back(particle.get_location()[d]);
    }
    return state;
  }
} // namespace scene_parts
