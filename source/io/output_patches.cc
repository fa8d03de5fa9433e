#include <frost/io/output_patches.h>
#include <frost/mpm/background_grid.h>
#include <frost/mpm/material_point_properties.h>
#include <frost/mpm/property_fields.h>

#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/particles/particle_handler.h>

namespace frost
{
  template <int dim>
  void
  build_grid_patches(dealii::DataOut<dim, dim>      &data_out,
                     const mpm::BackgroundGrid<dim> &grid,
                     const NodalFields              &nodal_fields)
  {
    data_out.attach_dof_handler(grid.dof_handler);
    for (const auto &[name, vector] : nodal_fields)
      data_out.add_data_vector(*vector, name);
    dealii::Vector<float> subdomain(grid.triangulation.n_active_cells());
    subdomain = static_cast<float>(grid.triangulation.locally_owned_subdomain());
    data_out.add_data_vector(subdomain, "subdomain");
    data_out.build_patches(grid.mapping);
  }


  template <int dim>
  void
  PointPatches<dim>::build_patches(const dealii::Particles::ParticleHandler<dim, dim> &particles)
  {
    // The written properties, in the order of the property layout; dataset 0 is the id.
    std::vector<unsigned int> columns;
    names.assign(1, "id");
    vectors.clear();
    for (const auto &field : mpm::property_fields<dim>())
    {
      if (!field.in_output)
        continue;
      if (field.is_vector)
        vectors.emplace_back(columns.size() + 1,
                             columns.size() + field.n_components,
                             field.name,
                             dealii::DataComponentInterpretation::component_is_part_of_vector);
      for (unsigned int c = 0; c < field.n_components; ++c)
      {
        columns.push_back(field.first + c);
        names.push_back(field.is_vector || field.component_names.empty()
                            ? field.name
                            : field.component_names[c]);
      }
    }
    patches.resize(particles.n_locally_owned_particles());
    std::size_t k = 0;
    for (const auto &particle : particles)
    {
      auto &patch       = patches[k];
      patch.vertices[0] = particle.get_location();
      patch.patch_index = k++;
      patch.data.reinit(columns.size() + 1, 1);
      patch.data(0, 0) = static_cast<float>(particle.get_id());
      const auto props = particle.get_properties();
      for (std::size_t c = 0; c < columns.size(); ++c)
        patch.data(c + 1, 0) = static_cast<float>(props[columns[c]]);
    }
  }


  template <int dim>
  const std::vector<dealii::DataOutBase::Patch<0, dim>> &
  PointPatches<dim>::get_patches() const
  {
    return patches;
  }


  template <int dim>
  std::vector<std::string>
  PointPatches<dim>::get_dataset_names() const
  {
    return names;
  }


  template <int dim>
  std::vector<std::tuple<unsigned int,
                         unsigned int,
                         std::string,
                         dealii::DataComponentInterpretation::DataComponentInterpretation>>
  PointPatches<dim>::get_nonscalar_data_ranges() const
  {
    return vectors;
  }


  template void
  build_grid_patches<2>(dealii::DataOut<2, 2> &,
                        const mpm::BackgroundGrid<2> &,
                        const NodalFields &);
  template class PointPatches<2>;
} // namespace frost
