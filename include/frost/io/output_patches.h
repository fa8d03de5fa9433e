#pragma once

#include <frost/io/field_output.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/numerics/data_component_interpretation.h>

#include <string>
#include <tuple>
#include <vector>

namespace dealii::Particles
{
  template <int dim, int spacedim>
  class ParticleHandler;
}

namespace dealii
{
  template <int dim, int spacedim>
  class DataOut;
}

namespace frost
{
  /**
   * The grid's output patches, the same for every format: the nodal fields @p nodal_fields and
   * the subdomain of each cell, on @p grid's mapping. Only the patches are kept: @p data_out
   * is for writing, not for building again.
   */
  template <int dim>
  void
  build_grid_patches(dealii::DataOut<dim, dim>      &data_out,
                     const mpm::BackgroundGrid<dim> &grid,
                     const NodalFields              &nodal_fields);


  /**
   * The material points as output patches, one vertex per point: its id, then every property the
   * field output carries (mpm::property_fields() with in_output): vectors as one field, symmetric
   * tensors as their named components. The bookkeeping properties are left out, where
   * Particles::DataOut would write them as nameless fields. The VTU and the HDF5 output write
   * these, so the two carry the same fields.
   */
  template <int dim>
  class PointPatches : public dealii::DataOutInterface<0, dim>
  {
  public:
    /// Builds the patches of the locally owned points of @p particles.
    void
    build_patches(const dealii::Particles::ParticleHandler<dim, dim> &particles);

  private:
    const std::vector<dealii::DataOutBase::Patch<0, dim>> &
    get_patches() const override;

    std::vector<std::string>
    get_dataset_names() const override;

    std::vector<std::tuple<unsigned int,
                           unsigned int,
                           std::string,
                           dealii::DataComponentInterpretation::DataComponentInterpretation>>
    get_nonscalar_data_ranges() const override;

    std::vector<dealii::DataOutBase::Patch<0, dim>> patches;
    std::vector<std::string>                        names;
    std::vector<std::tuple<unsigned int,
                           unsigned int,
                           std::string,
                           dealii::DataComponentInterpretation::DataComponentInterpretation>>
        vectors;
  };
} // namespace frost
