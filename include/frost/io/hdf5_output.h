#pragma once

#include <frost/io/field_output.h>

#include <string>
#include <vector>

namespace frost
{
  /**
   * Field output in HDF5 with XDMF indices ('Output/Format = hdf5'): OUTPUT/solution-NNNNN.h5
   * (the grid's fields) and OUTPUT/particles-NNNNN.h5 (the material points with the fields of the
   * VTU output), each one file for all ranks written with parallel HDF5, and OUTPUT/solution.xdmf
   * and OUTPUT/particles.xdmf, which index every output of the run: ParaView opens the whole run
   * from one of them. The .xdmf files are replaced atomically after every output, so an
   * interrupted run leaves valid ones.
   */
  template <int dim>
  class Hdf5Output : public FieldOutput<dim>
  {
  public:
    explicit Hdf5Output(const std::string &directory);

    void
    write(const mpm::BackgroundGrid<dim> &grid,
          const mpm::MaterialPoints<dim> &points,
          const NodalFields              &nodal_fields,
          double                          time) override;

    /// "hdf5", the counter and the XDMF entries written so far.
    std::string
    serialize() const override;

    void
    deserialize(const std::string &bytes) override;

    unsigned int
    n_outputs() const override
    {
      return counter;
    }

  private:
    std::string  directory;
    unsigned int counter = 0;
    /// The XDMF text of each output's grid, as written into the .xdmf files.
    std::vector<std::string> solution_entries, particle_entries;
  };
} // namespace frost
