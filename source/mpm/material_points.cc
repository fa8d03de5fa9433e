#include <frost/base/expression.h>
#include <frost/base/input_error.h>
#include <frost/mpm/material_points.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace frost
{
  namespace mpm
  {
    template <int dim>
    MaterialPoints<dim>::MaterialPoints(const BackgroundGrid<dim> &grid)
        : particle_handler(grid.triangulation, grid.mapping, Layout::n_properties)
        , grid(grid)
    {
    }


    template <int dim>
    void
    MaterialPoints<dim>::generate(const MaterialPointParameters     &parameters,
                                  const physics::MaterialParameters &material)
    {
      const Expression<dim> region(parameters.region, "Material points/Region");
      const Expression<dim> material_id(parameters.material_id, "Material points/Material id");
      const Expression<dim> temperature(parameters.initial_temperature,
                                        "Material points/Initial temperature");
      const Expression<dim> pressure(parameters.initial_pore_pressure,
                                     "Material points/Initial pore pressure");
      std::vector<std::unique_ptr<Expression<dim>>> stress;
      for (const auto &text : parameters.initial_stress)
        stress.push_back(
            std::make_unique<Expression<dim>>(text, "Material points/Initial effective stress"));
      const unsigned int k     = parameters.points_per_direction;
      unsigned int       n_sub = 1;
      for (unsigned int d = 0; d < dim; ++d)
        n_sub *= k;

      particle_handler.clear();
      std::string error; // the first bad material id of this rank
      for (const auto &cell : grid.triangulation.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        const double sub_volume = cell->measure() / n_sub;
        for (unsigned int s = 0; s < n_sub; ++s)
        {
          dealii::Point<dim> unit;
          for (unsigned int d = 0, rest = s; d < dim; ++d, rest /= k)
            unit[d] = ((rest % k) + 0.5) / k;
          const dealii::Point<dim> x = grid.mapping.transform_unit_to_real_cell(cell, unit);
          if (!(region.value(x, 0.0) > 0.0))
            continue;
          const double which = material_id.value(x, 0.0);
          if (!(which >= 0 && which < material.stress_models.size() && which == std::floor(which)))
          {
            char where[200];
            std::snprintf(where, sizeof(where), "%g", which);
            std::string at;
            for (unsigned int d = 0; d < dim; ++d)
              at += (d == 0 ? "" : ", ") + std::to_string(x[d]);
            if (error.empty())
              error = "Entry 'Material points/Material id' is " + std::string(where) + " at (" +
                      at + "); allowed are the integers 0 to " +
                      std::to_string(material.stress_models.size() - 1) +
                      " (one per 'Material/Effective stress model' entry).";
            continue;
          }
          const dealii::types::particle_index id =
              static_cast<dealii::types::particle_index>(cell->global_active_cell_index()) * n_sub +
              s;
          auto it =
              particle_handler.insert_particle(dealii::Particles::Particle<dim>(x, unit, id), cell);
          auto props = it->get_properties();
          std::fill(props.begin(), props.end(), 0.0);
          props[Layout::material_id]    = which;
          props[Layout::volume]         = sub_volume;
          props[Layout::initial_volume] = sub_volume;
          // Grains and pore ice make the solid phase, pore water the liquid (Eq. 1).
          const double T                   = temperature.value(x, 0.0);
          const double S_l                 = material.liquid_saturation(T);
          const auto   n                   = physics::VolumeFractions::of(material.porosity, S_l);
          props[Layout::temperature]       = T;
          props[Layout::liquid_saturation] = S_l;
          props[Layout::porosity]          = material.porosity;
          props[Layout::pore_pressure]     = pressure.value(x, 0.0);
          // xx, yy, xy in 2D: the layout's symmetric order.
          for (unsigned int c = 0; c < stress.size() && c < Layout::n_sym; ++c)
            props[Layout::effective_stress + c] = stress[c]->value(x, 0.0);
          props[Layout::solid_mass] =
              (n.n_s * material.phases.rho_s + n.n_c * material.phases.rho_c) * sub_volume;
          props[Layout::liquid_mass] = n.n_l * material.phases.rho_l * sub_volume;
          for (unsigned int d = 0; d < dim; ++d)
            props[Layout::domain_half_length + d] = 0.5 * cell->extent_in_direction(d) / k;
          // A point's domain face lies on the material's surface facing grid face f when no
          // material lies between it and that face of the grid: on the grid's face itself, or on
          // the free surface of a region with room beyond it (heave). Tractions on f act there.
          unsigned int faces = 0;
          for (unsigned int d = 0; d < dim; ++d)
          {
            const double spacing = cell->extent_in_direction(d) / k;
            for (const int side : {0, 1})
            {
              bool               material_beyond = false;
              dealii::Point<dim> y               = x;
              const double       step            = side == 0 ? -spacing : spacing;
              for (y[d] += step; y[d] > grid.lower[d] && y[d] < grid.upper[d]; y[d] += step)
                if (region.value(y, 0.0) > 0.0)
                {
                  material_beyond = true;
                  break;
                }
              if (!material_beyond)
                faces |= 1u << (2 * d + side);
            }
          }
          props[Layout::boundary_faces] = faces;
        }
      }
      // The first rank with a bad material id names it, on every rank.
      throw_on_every_rank(error, grid.comm);
      particle_handler.update_cached_numbers();
    }


    template <int dim>
    double
    MaterialPoints<dim>::global_sum(const unsigned int index) const
    {
      double local = 0;
      for (const auto &p : particle_handler)
        local += p.get_properties()[index];
      return dealii::Utilities::MPI::sum(local, grid.comm);
    }

    template class MaterialPoints<2>;
  } // namespace mpm
} // namespace frost
