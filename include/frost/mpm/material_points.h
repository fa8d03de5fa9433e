#pragma once

#include <frost/mpm/background_grid.h>
#include <frost/mpm/material_point_parameters.h>
#include <frost/mpm/material_point_properties.h>
#include <frost/physics/material_parameters.h>

#include <deal.II/particles/particle_handler.h>

namespace frost
{
  namespace mpm
  {
    /**
     * The material points: deal.II particles whose properties hold the macroscale state in the
     * layout of PropertyLayout<dim>.
     */
    template <int dim>
    class MaterialPoints
    {
    public:
      using Layout = PropertyLayout<dim>;

      explicit MaterialPoints(const BackgroundGrid<dim> &grid);

      /**
       * Generates k^dim points per locally owned cell whose centre of the sub-cell lies in the
       * region of @p parameters. Each point gets the volume of its sub-cell. The global id of a
       * point is (global active cell index) k^dim + (sub-cell index): the same whatever the number
       * of ranks, so that results can be compared across partitions.
       */
      void
      generate(const MaterialPointParameters     &parameters,
               const physics::MaterialParameters &material);

      /// Number of points on all ranks.
      dealii::types::particle_index
      n_global_points() const
      {
        return particle_handler.n_global_particles();
      }

      /// Sum over all points of the property @p index (collective).
      double
      global_sum(unsigned int index) const;

      dealii::Particles::ParticleHandler<dim> particle_handler;

    private:
      const BackgroundGrid<dim> &grid;
    };
  } // namespace mpm
} // namespace frost
