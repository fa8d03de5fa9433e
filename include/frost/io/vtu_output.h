#pragma once

#include <frost/io/field_output.h>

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
  class VtuOutput : public FieldOutput<dim>
  {
  public:
    explicit VtuOutput(const std::string &directory);

    void
    write(const mpm::BackgroundGrid<dim> &grid,
          const mpm::MaterialPoints<dim> &points,
          const NodalFields              &nodal_fields,
          double                          time) override;

    /// Counter and .pvd records, for a checkpoint.
    std::string
    serialize() const override;

    /// Continues the numbering and the .pvd files of a checkpointed run.
    void
    deserialize(const std::string &bytes) override;

    unsigned int
    n_outputs() const override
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
