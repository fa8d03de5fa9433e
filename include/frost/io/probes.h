#pragma once

#include <frost/mpm/material_points.h>

#include <deal.II/base/point.h>

#include <fstream>
#include <string>
#include <vector>

namespace frost
{
  /**
   * Lagrangian probes (doc/architecture.md, Outputs): named points, each following the material
   * point nearest to it at the start, written to OUTPUT/probes.csv as 'time,NAME:FIELD,...' with
   * the fields ux, uy, T, p, Sl, eps_v, eps_d, sigma_v, sigma_d (SI units; stresses are effective,
   * tension positive; p compression positive; the invariants of Eqs. 54-57). The values do not
   * depend on the number of ranks: each point is found by its global id.
   */
  template <int dim>
  class Probes
  {
  public:
    static constexpr unsigned int n_fields = 9;
    static const char *const      field_names[n_fields];

    /// Parses 'NAME = x, y; ...' (@p entry names the parameter for messages).
    Probes(const std::string &text, const std::string &entry);

    bool
    empty() const
    {
      return names.empty();
    }

    /// Chooses for every probe the point nearest to it now, ties to the smallest id
    /// (collective). A scene chooses at the start, where the points lie as generated: a
    /// preparation stage moves them by round-off-sized amounts that would otherwise decide a tie.
    void
    select(const mpm::MaterialPoints<dim> &points, MPI_Comm comm);

    /// Attaches every probe to its point (chosen now if select() was not called) and opens
    /// @p file on rank 0 (collective).
    void
    attach(const mpm::MaterialPoints<dim> &points, const std::string &file, MPI_Comm comm);

    /// Follows the points that @p renamed (old id, new id, sorted) merged others into.
    void
    rename(
        const std::vector<std::pair<dealii::types::particle_index, dealii::types::particle_index>>
            &renamed);

    /// Follows the points @p ids (a checkpoint's, written before the probes were attached: in a
    /// preparation stage), as if select() had chosen them.
    void
    follow(const std::vector<dealii::types::particle_index> &ids);

    /// Continues from a checkpoint: the probes follow @p ids again, and rank 0 rewrites @p file
    /// with @p content (the rows written before the checkpoint) and appends to it.
    void
    reattach(const std::vector<dealii::types::particle_index> &ids,
             const std::string                                &file,
             const std::string                                &content,
             MPI_Comm                                          comm);

    /// The ids of the points the probes follow (after attach).
    const std::vector<dealii::types::particle_index> &
    attached_ids() const
    {
      return ids;
    }

    /// Values of all probes (probe-major, n_fields each), the same on every rank (collective).
    std::vector<double>
    values(const mpm::MaterialPoints<dim> &points, MPI_Comm comm) const;

    /// Appends one row at @p time (collective).
    void
    record(const mpm::MaterialPoints<dim> &points, double time, MPI_Comm comm);

    const std::vector<std::string> &
    probe_names() const
    {
      return names;
    }

    /// Writes the rows recorded so far to the file (rank 0's; nothing elsewhere).
    void
    flush()
    {
      if (out.is_open())
        out.flush();
    }

  private:
    std::vector<std::string>                   names;
    std::vector<dealii::Point<dim>>            locations;
    std::vector<dealii::types::particle_index> ids;
    std::ofstream                              out;
    std::string                                file_name;
  };
} // namespace frost
