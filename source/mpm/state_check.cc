#include <frost/base/input_error.h>
#include <frost/mpm/state_check.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace frost
{
  namespace mpm
  {
    template <int dim>
    std::string
    property_name(const unsigned int index)
    {
      using L = PropertyLayout<dim>;
      // The layout's fields in order: first index and name; a field's size is the distance to
      // the next. Vectors take the suffixes x, y (, z), symmetric tensors xx, yy, (zz,) xy (, xz,
      // yz).
      static const std::pair<unsigned int, const char *> fields[] = {
          {L::material_id, "material id"},
          {L::volume, "volume"},
          {L::initial_volume, "initial volume"},
          {L::solid_mass, "solid mass"},
          {L::liquid_mass, "liquid mass"},
          {L::temperature, "temperature"},
          {L::pore_pressure, "pore pressure"},
          {L::liquid_saturation, "liquid saturation"},
          {L::porosity, "porosity"},
          {L::solid_velocity, "solid velocity"},
          {L::liquid_velocity, "liquid velocity"},
          {L::displacement, "displacement"},
          {L::effective_stress, "effective stress"},
          {L::domain_half_length, "domain half length"},
          {L::temperature_gradient, "temperature gradient"},
          {L::strain, "strain"},
          {L::pressure_gradient, "pressure gradient"},
          {L::boundary_faces, "boundary faces"},
          {L::rve, "rve"},
          {L::deformation_history, "deformation history"},
          {L::history_ice_saturation, "history ice saturation"},
          {L::n_properties, ""}};
      static const char *vector[]    = {"x", "y", "z"};
      static const char *symmetric[] = {"xx", "yy", "xy", "xx", "yy", "zz", "xy", "xz", "yz"};
      for (unsigned int f = 0; fields[f].first != L::n_properties; ++f)
        if (index < fields[f + 1].first)
        {
          const unsigned int size = fields[f + 1].first - fields[f].first,
                             k    = index - fields[f].first;
          if (size == 1)
            return fields[f].second;
          static const char *full[] =
              {"xx", "xy", "yx", "yy", "xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"};
          if (size == dim * dim)
            return std::string(fields[f].second) + " " + full[(dim == 2 ? 0 : 4) + k];
          return std::string(fields[f].second) + " " +
                 (size == L::n_sym ? symmetric[(dim == 2 ? 0 : 3) + k] : vector[k]);
        }
      return "property " + std::to_string(index);
    }


    template <int dim>
    std::string
    first_non_finite(const MaterialPoints<dim>                                      &points,
                     const std::vector<std::pair<std::string, const NodalVector *>> &nodal,
                     const ParticleGridWeights<dim>                                 *weights)
    {
      char line[256];
      for (const auto &p : points.particle_handler)
      {
        const auto  props = p.get_properties();
        std::string fields;
        for (unsigned int k = 0; k < PropertyLayout<dim>::n_properties; ++k)
          if (!std::isfinite(props[k]))
          {
            std::snprintf(line,
                          sizeof(line),
                          "%s = %s",
                          property_name<dim>(k).c_str(),
                          std::isnan(props[k]) ? "NaN"
                          : props[k] > 0       ? "inf"
                                               : "-inf");
            fields += (fields.empty() ? "" : ", ") + std::string(line);
          }
        if (!fields.empty())
        {
          const auto x = p.get_location();
          std::snprintf(line,
                        sizeof(line),
                        "material point %llu at (%.6g, %.6g): ",
                        static_cast<unsigned long long>(p.get_id()),
                        x[0],
                        x[1]);
          return line + fields;
        }
      }
      for (const auto &[name, v] : nodal)
        if (v != nullptr && weights != nullptr && v->size() > 0)
          for (const auto i : v->locally_owned_elements())
            if (!std::isfinite((*v)[i]))
            {
              const auto &x = weights->position(i);
              std::snprintf(line,
                            sizeof(line),
                            "grid node %llu at (%.6g, %.6g): %s = %s",
                            static_cast<unsigned long long>(i),
                            x[0],
                            x[1],
                            name.c_str(),
                            std::isnan((*v)[i]) ? "NaN"
                            : (*v)[i] > 0       ? "inf"
                                                : "-inf");
              return line;
            }
      return "";
    }


    template <int dim>
    std::string
    find_non_finite(const MaterialPoints<dim>                                      &points,
                    const std::vector<std::pair<std::string, const NodalVector *>> &nodal,
                    const ParticleGridWeights<dim>                                 *weights,
                    const MPI_Comm                                                  comm)
    {
      return first_message(first_non_finite(points, nodal, weights), comm);
    }

    template <int dim>
    void
    StateExtremes::update(const MaterialPoints<dim> &points, const double time)
    {
      using L = PropertyLayout<dim>;
      for (const auto &p : points.particle_handler)
      {
        const auto   props    = p.get_properties();
        const double pressure = std::abs(props[L::pore_pressure]);
        if (pressure > largest_pressure)
        {
          largest_pressure      = pressure;
          largest_pressure_time = time;
        }
        lowest_temperature  = std::min(lowest_temperature, props[L::temperature]);
        highest_temperature = std::max(highest_temperature, props[L::temperature]);
        double u2           = 0;
        for (unsigned int d = 0; d < dim; ++d)
          u2 += props[L::displacement + d] * props[L::displacement + d];
        largest_displacement = std::max(largest_displacement, std::sqrt(u2));
      }
    }


    StateExtremes
    StateExtremes::reduced(const MPI_Comm comm) const
    {
      StateExtremes r;
      // The time of the largest pressure is that of the rank that holds it.
      const double global_p   = dealii::Utilities::MPI::max(largest_pressure, comm);
      r.largest_pressure      = global_p;
      r.largest_pressure_time = dealii::Utilities::MPI::min(
          largest_pressure == global_p ? largest_pressure_time
                                       : std::numeric_limits<double>::infinity(),
          comm);
      r.lowest_temperature   = dealii::Utilities::MPI::min(lowest_temperature, comm);
      r.highest_temperature  = dealii::Utilities::MPI::max(highest_temperature, comm);
      r.largest_displacement = dealii::Utilities::MPI::max(largest_displacement, comm);
      return r;
    }


    template void
    StateExtremes::update<2>(const MaterialPoints<2> &, double);
    template std::string
    property_name<2>(unsigned int);
    template std::string
    first_non_finite<2>(const MaterialPoints<2> &,
                        const std::vector<std::pair<std::string, const NodalVector *>> &,
                        const ParticleGridWeights<2> *);
    template std::string
    find_non_finite<2>(const MaterialPoints<2> &,
                       const std::vector<std::pair<std::string, const NodalVector *>> &,
                       const ParticleGridWeights<2> *,
                       MPI_Comm);
  } // namespace mpm
} // namespace frost
