#pragma once

#include <frost/mpm/material_points.h>
#include <frost/mpm/particle_to_grid.h>
#include <frost/mpm/shape_functions.h>

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace frost
{
  namespace mpm
  {
    /// The name of property @p index of PropertyLayout<dim> ("temperature", "solid velocity y").
    template <int dim>
    std::string
    property_name(unsigned int index);

    /**
     * Looks for a value that is not finite (NaN or inf) in the state: every property of every
     * local material point, then every owned entry of the nodal fields @p nodal (named; null
     * entries are skipped), whose node positions @p weights knows. Returns a description of the
     * first point or node found, with every field of it that is not finite ("material point 12
     * at (0.1, 8.95): temperature = NaN, liquid saturation = NaN"), or "" if all are finite.
     * Local to this rank.
     */
    template <int dim>
    std::string
    first_non_finite(const MaterialPoints<dim>                                      &points,
                     const std::vector<std::pair<std::string, const NodalVector *>> &nodal,
                     const ParticleGridWeights<dim>                                 *weights);

    /**
     * The collective form: the description of the lowest rank that found a value that is not
     * finite, on every rank, or "" on every rank. A scan of the points' properties and the
     * named nodal fields, cheap next to a step (doc/mpm.md), so the scene runs it after every
     * step and stops the run with this description before anything of that step is written.
     */
    template <int dim>
    std::string
    find_non_finite(const MaterialPoints<dim>                                      &points,
                    const std::vector<std::pair<std::string, const NodalVector *>> &nodal,
                    const ParticleGridWeights<dim>                                 *weights,
                    MPI_Comm                                                        comm);

    /**
     * The extremes a run reached, over its points after every step: what a user looks at first
     * when a parameter is pushed to its edge (doc/extremes.md). Local to a rank until reduced.
     */
    struct StateExtremes
    {
      double largest_pressure = 0, largest_pressure_time = 0;
      double lowest_temperature   = std::numeric_limits<double>::infinity();
      double highest_temperature  = -std::numeric_limits<double>::infinity();
      double largest_displacement = 0;

      /// Takes in the local points' state at @p time.
      template <int dim>
      void
      update(const MaterialPoints<dim> &points, double time);

      /// The extremes over all ranks (collective).
      StateExtremes
      reduced(MPI_Comm comm) const;
    };
  } // namespace mpm
} // namespace frost
