#include <frost/mpm/material_point_properties.h>
#include <frost/mpm/property_fields.h>

#include <stdexcept>

namespace frost
{
  namespace mpm
  {
    namespace
    {
      template <int dim>
      std::vector<PropertyField>
      make_fields()
      {
        using L = PropertyLayout<dim>;
        const std::vector<std::string> stress =
            dim == 2 ? std::vector<std::string>{"sxx", "syy", "sxy"}
                     : std::vector<std::string>{"sxx", "syy", "szz", "sxy", "sxz", "syz"};
        const std::vector<std::string> strain =
            dim == 2 ? std::vector<std::string>{"exx", "eyy", "exy"}
                     : std::vector<std::string>{"exx", "eyy", "ezz", "exy", "exz", "eyz"};
        auto scalar = [](const char *name, unsigned int at, const char *unit) {
          return PropertyField{name, at, 1, unit, false, {}, true};
        };
        auto vector = [](const char *name, unsigned int at, const char *unit) {
          return PropertyField{name, at, dim, unit, true, {}, true};
        };
        std::vector<PropertyField> f = {
            scalar("material_id", L::material_id, "1"),
            scalar("volume", L::volume, dim == 2 ? "m^3/m" : "m^3"),
            scalar("initial_volume", L::initial_volume, dim == 2 ? "m^3/m" : "m^3"),
            scalar("solid_mass", L::solid_mass, dim == 2 ? "kg/m" : "kg"),
            scalar("liquid_mass", L::liquid_mass, dim == 2 ? "kg/m" : "kg"),
            scalar("T", L::temperature, "C"),
            scalar("p", L::pore_pressure, "Pa"),
            scalar("Sl", L::liquid_saturation, "1"),
            scalar("porosity", L::porosity, "1"),
            vector("v_s", L::solid_velocity, "m/s"),
            vector("v_l", L::liquid_velocity, "m/s"),
            vector("u", L::displacement, "m"),
            PropertyField{"effective_stress",
                          L::effective_stress,
                          L::n_sym,
                          "Pa",
                          false,
                          stress,
                          true},
            vector("gimp_half_length", L::domain_half_length, "m"),
            vector("grad_T", L::temperature_gradient, "C/m"),
            PropertyField{"strain", L::strain, L::n_sym, "1", false, strain, true},
            vector("grad_p", L::pressure_gradient, "Pa/m"),
            PropertyField{"boundary_faces", L::boundary_faces, 1, "1", false, {}, false},
            scalar("rve", L::rve, "1"),
            PropertyField{"deformation_history",
                          L::deformation_history,
                          dim * dim,
                          "1",
                          false,
                          {},
                          false},
            PropertyField{"history_ice_saturation",
                          L::history_ice_saturation,
                          1,
                          "1",
                          false,
                          {},
                          false}};
        // Each property in exactly one field, in order.
        unsigned int next = 0;
        for (const auto &field : f)
        {
          if (field.first != next)
            throw std::logic_error("mpm::property_fields: field '" + field.name +
                                   "' does not follow the one before it");
          next += field.n_components;
        }
        if (next != L::n_properties)
          throw std::logic_error("mpm::property_fields: the fields do not cover the layout");
        return f;
      }
    } // namespace


    template <int dim>
    const std::vector<PropertyField> &
    property_fields()
    {
      static const std::vector<PropertyField> fields = make_fields<dim>();
      return fields;
    }


    template const std::vector<PropertyField> &
    property_fields<2>();
    template const std::vector<PropertyField> &
    property_fields<3>();
  } // namespace mpm
} // namespace frost
