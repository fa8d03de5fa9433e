#include <frost/mpm/state_check.h>

#include <deal.II/base/mpi.h>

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
      using L                   = PropertyLayout<dim>;
      static const char *axis   = "xyz";
      const auto         vector = [&](const char *name, const unsigned int first) -> std::string
      { return std::string(name) + " " + axis[index - first]; };
      const auto symmetric = [&](const char *name, const unsigned int first) -> std::string
      {
        // xx, yy, (zz,) xy (, xz, yz)
        static const char *c2[] = {"xx", "yy", "xy"};
        static const char *c3[] = {"xx", "yy", "zz", "xy", "xz", "yz"};
        return std::string(name) + " " + (dim == 2 ? c2 : c3)[index - first];
      };
      if (index == L::material_id)
        return "material id";
      if (index == L::volume)
        return "volume";
      if (index == L::initial_volume)
        return "initial volume";
      if (index == L::solid_mass)
        return "solid mass";
      if (index == L::liquid_mass)
        return "liquid mass";
      if (index == L::temperature)
        return "temperature";
      if (index == L::pore_pressure)
        return "pore pressure";
      if (index == L::liquid_saturation)
        return "liquid saturation";
      if (index == L::porosity)
        return "porosity";
      if (index < L::liquid_velocity)
        return vector("solid velocity", L::solid_velocity);
      if (index < L::displacement)
        return vector("liquid velocity", L::liquid_velocity);
      if (index < L::effective_stress)
        return vector("displacement", L::displacement);
      if (index < L::domain_half_length)
        return symmetric("effective stress", L::effective_stress);
      if (index < L::temperature_gradient)
        return vector("domain half length", L::domain_half_length);
      if (index < L::strain)
        return vector("temperature gradient", L::temperature_gradient);
      if (index < L::pressure_gradient)
        return symmetric("strain", L::strain);
      if (index < L::boundary_faces)
        return vector("pressure gradient", L::pressure_gradient);
      if (index == L::boundary_faces)
        return "boundary faces";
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
      std::string what  = first_non_finite(points, nodal, weights);
      const int   n     = dealii::Utilities::MPI::n_mpi_processes(comm);
      const int   first = dealii::Utilities::MPI::min(
          what.empty() ? n : int(dealii::Utilities::MPI::this_mpi_process(comm)),
          comm);
      if (first == n)
        return "";
      return n > 1 ? dealii::Utilities::MPI::broadcast(comm, what, first) : what;
    }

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
