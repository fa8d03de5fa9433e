#pragma once

#include <frost/mpm/background_grid.h>
#include <frost/mpm/material_points.h>
#include <frost/mpm/particle_to_grid.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace frost
{
  struct OutputParameters;

  /// The grid's nodal fields to write, by name.
  using NodalFields = std::vector<std::pair<std::string, const mpm::NodalVector *>>;

  /**
   * The field output of a run: the grid's nodal fields and every material point with its
   * properties (mpm::property_fields()), at the initial state, every output interval and the end.
   * 'Output/Format' chooses the files (VtuOutput, Hdf5Output). An implementation keeps records of
   * what it wrote, so that a restarted run continues its numbering and its index files.
   */
  template <int dim>
  class FieldOutput
  {
  public:
    virtual ~FieldOutput() = default;

    /// Collective. Throws WriteError (on every rank) if a file cannot be written.
    virtual void
    write(const mpm::BackgroundGrid<dim> &grid,
          const mpm::MaterialPoints<dim> &points,
          const NodalFields              &nodal_fields,
          double                          time) = 0;

    /// Counter and records, for a checkpoint.
    virtual std::string
    serialize() const = 0;

    /// Continues the numbering and the records of a checkpointed run; throws InputError if the
    /// records are of another format or malformed.
    virtual void
    deserialize(const std::string &bytes) = 0;

    virtual unsigned int
    n_outputs() const = 0;
  };

  /// The output 'Output/Format' asks for, writing to 'Output/Directory'.
  template <int dim>
  std::unique_ptr<FieldOutput<dim>>
  make_field_output(const OutputParameters &parameters);
} // namespace frost
