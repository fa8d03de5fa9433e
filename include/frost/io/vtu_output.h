#pragma once

#include <frost/mpm/background_grid.h>
#include <frost/mpm/material_points.h>
#include <frost/mpm/particle_to_grid.h>

#include <string>
#include <utility>
#include <vector>

namespace frost
{
  /**
   * Field output in the documented format: OUTPUT/solution.pvd with solution-NNNNN.pvtu (grid
   * fields) and OUTPUT/particles.pvd with particles-NNNNN.pvtu (material-point fields).
   * The .pvd records are rewritten after every output, so an interrupted run leaves valid files.
   */
  template <int dim>
  class VtuOutput
  {
  public:
    explicit VtuOutput(const std::string &directory);

    void
    write(const mpm::BackgroundGrid<dim>                                      &grid,
          const mpm::MaterialPoints<dim>                                      &points,
          const std::vector<std::pair<std::string, const mpm::NodalVector *>> &nodal_fields,
          double                                                               time);

    /// Counter and .pvd records, for a checkpoint.
    std::string
    serialize() const;

    /// Continues the numbering and the .pvd files of a checkpointed run.
    void
    deserialize(const std::string &bytes);

    unsigned int
    n_outputs() const
    {
      return counter;
    }

  private:
    /// Writes this rank's piece NAME-NNNNN.RRRR.vtu and, on rank 0, NAME-NNNNN.pvtu; returns the
    /// name of the .pvtu file.
    template <class DataOutType>
    std::string
    write_pieces(DataOutType &data_out, const std::string &base, MPI_Comm comm) const;

    std::string                                 directory;
    unsigned int                                counter = 0;
    std::vector<std::pair<double, std::string>> solution_records, particle_records;
  };
} // namespace frost
