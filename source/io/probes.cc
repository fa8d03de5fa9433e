#include <frost/base/input_error.h>
#include <frost/dem/tensor2.h>
#include <frost/io/probes.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace frost
{
  template <int dim>
  const char *const Probes<dim>::field_names[n_fields] =
      {"ux", "uy", "T", "p", "Sl", "eps_v", "eps_d", "sigma_v", "sigma_d"};


  template <int dim>
  Probes<dim>::Probes(const std::string &text, const std::string &entry)
  {
    for (const std::string &item : dealii::Utilities::split_string_list(text, ';'))
    {
      if (item.empty())
        continue;
      const auto               eq   = item.find('=');
      const std::string        name = dealii::Utilities::trim(item.substr(0, eq));
      std::vector<std::string> xyz;
      if (eq != std::string::npos)
        xyz = dealii::Utilities::split_string_list(item.substr(eq + 1), ',');
      bool ok =
          !name.empty() && xyz.size() == dim && name.find_first_of(",: ") == std::string::npos;
      dealii::Point<dim> x;
      for (unsigned int d = 0; ok && d < dim; ++d)
      {
        try
        {
          std::size_t used = 0;
          x[d]             = std::stod(xyz[d], &used);
          ok               = used == xyz[d].size();
        }
        catch (const std::exception &)
        {
          ok = false;
        }
      }
      if (!ok)
        throw InputError("Entry '" + entry + "': '" + item +
                         "' is not 'NAME = x, y' (a name without spaces, commas or colons, and " +
                         std::to_string(dim) + " coordinates in m).");
      for (const auto &other : names)
        if (other == name)
          throw InputError("Entry '" + entry + "': the probe name '" + name + "' is used twice.");
      names.push_back(name);
      locations.push_back(x);
    }
  }


  template <int dim>
  void
  Probes<dim>::select(const mpm::MaterialPoints<dim> &points, const MPI_Comm comm)
  {
    ids.assign(names.size(), 0);
    for (unsigned int k = 0; k < names.size(); ++k)
    {
      double                        best = std::numeric_limits<double>::max();
      dealii::types::particle_index id = std::numeric_limits<dealii::types::particle_index>::max();
      for (const auto &p : points.particle_handler)
      {
        const double d = p.get_location().distance(locations[k]);
        // Ties go to the smallest id, whatever the partition.
        if (d < best || (d == best && p.get_id() < id))
        {
          best = d;
          id   = p.get_id();
        }
      }
      const double global_best = dealii::Utilities::MPI::min(best, comm);
      if (best != global_best)
        id = std::numeric_limits<dealii::types::particle_index>::max();
      ids[k] = dealii::Utilities::MPI::min(id, comm);
      if (ids[k] == std::numeric_limits<dealii::types::particle_index>::max())
        throw InputError("Output/Probes: there are no material points for probe '" + names[k] +
                         "'.");
    }
  }


  template <int dim>
  void
  Probes<dim>::attach(const mpm::MaterialPoints<dim> &points,
                      const std::string              &file,
                      const MPI_Comm                  comm)
  {
    if (ids.size() != names.size())
      select(points, comm);
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      file_name = file;
      out.open(file);
      out << "time";
      for (const auto &name : names)
        for (const char *field : field_names)
          out << ',' << name << ':' << field;
      out << '\n';
    }
  }


  template <int dim>
  void
  Probes<dim>::follow(const std::vector<dealii::types::particle_index> &new_ids)
  {
    if (new_ids.size() != names.size())
      throw InputError("The checkpoint has " + std::to_string(new_ids.size()) +
                       " probes and 'Output/Probes' names " + std::to_string(names.size()) +
                       "; the probes cannot change on a restart.");
    ids = new_ids;
  }


  template <int dim>
  void
  Probes<dim>::reattach(const std::vector<dealii::types::particle_index> &new_ids,
                        const std::string                                &file,
                        const std::string                                &content,
                        const MPI_Comm                                    comm)
  {
    follow(new_ids);
    std::string error;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      file_name = file;
      out.open(file, std::ios::trunc);
      out << content;
      error = write_failure(out, file);
    }
    throw_write_error_on_every_rank(error, comm);
  }


  template <int dim>
  void
  Probes<dim>::rename(
      const std::vector<std::pair<dealii::types::particle_index, dealii::types::particle_index>>
          &renamed)
  {
    for (auto &id : ids)
    {
      const auto it = std::lower_bound(renamed.begin(),
                                       renamed.end(),
                                       std::make_pair(id, dealii::types::particle_index(0)));
      if (it != renamed.end() && it->first == id)
        id = it->second;
    }
  }


  template <int dim>
  std::vector<double>
  Probes<dim>::values(const mpm::MaterialPoints<dim> &points, const MPI_Comm comm) const
  {
    using Layout = mpm::PropertyLayout<dim>;
    std::vector<double>                                        values(names.size() * n_fields, 0.0);
    std::multimap<dealii::types::particle_index, unsigned int> probe_of;
    for (unsigned int k = 0; k < ids.size(); ++k)
      probe_of.emplace(ids[k], k);
    for (const auto &p : points.particle_handler)
    {
      const auto range = probe_of.equal_range(p.get_id());
      for (auto it = range.first; it != range.second; ++it)
      {
        const auto props = p.get_properties();
        double    *v     = &values[it->second * n_fields];
        v[0]             = props[Layout::displacement + 0];
        v[1]             = props[Layout::displacement + 1];
        v[2]             = props[Layout::temperature];
        v[3]             = props[Layout::pore_pressure];
        v[4]             = props[Layout::liquid_saturation];
        // The invariants of Eqs. 54-57, as the RVEs report them (symmetric order xx, yy, xy).
        const dem::Mat2 strain{props[Layout::strain],
                               props[Layout::strain + 2],
                               props[Layout::strain + 2],
                               props[Layout::strain + 1]};
        const dem::Mat2 stress{props[Layout::effective_stress],
                               props[Layout::effective_stress + 2],
                               props[Layout::effective_stress + 2],
                               props[Layout::effective_stress + 1]};
        v[5] = dem::volumetric_strain(strain);
        v[6] = dem::deviatoric_strain(strain);
        v[7] = dem::mean_stress(stress);
        v[8] = dem::deviatoric_stress(stress);
      }
    }
    std::vector<double> global(values.size());
    dealii::Utilities::MPI::sum(dealii::ArrayView<const double>(values.data(), values.size()),
                                comm,
                                dealii::ArrayView<double>(global.data(), global.size()));
    return global;
  }


  template <int dim>
  void
  Probes<dim>::record(const mpm::MaterialPoints<dim> &points, const double time, MPI_Comm comm)
  {
    const auto  v = values(points, comm);
    std::string error;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      char buffer[32];
      std::snprintf(buffer, sizeof(buffer), "%.10g", time);
      out << buffer;
      for (const double x : v)
      {
        std::snprintf(buffer, sizeof(buffer), ",%.12g", x);
        out << buffer;
      }
      out << '\n';
      error = write_failure(out, file_name);
      if (!error.empty())
        error += "; a restart from the last checkpoint rewrites it";
    }
    // Every rank stops, not rank 0 alone.
    throw_write_error_on_every_rank(error, comm);
  }

  template class Probes<2>;
} // namespace frost
