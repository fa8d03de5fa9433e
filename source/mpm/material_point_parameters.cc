#include <frost/base/input_error.h>
#include <frost/mpm/material_point_parameters.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

namespace frost
{
  namespace mpm
  {
    void
    MaterialPointParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Material points");
      prm.declare_entry("Points per cell direction",
                        "2",
                        dealii::Patterns::Integer(1, 8),
                        "Material points per cell and coordinate direction (k gives k^dim points "
                        "per cell), placed at the centres of a k x k subdivision of the cell.");
      prm.declare_entry("Region",
                        "1",
                        dealii::Patterns::Anything(),
                        "Where material points are generated: a muparser expression of x, y (and "
                        "z) that is positive inside the material, e.g. 'y < 9' in a grid up to "
                        "y = 10 leaves room for heave; 'Mechanics/Traction' on 'top' then acts "
                        "on the surface y = 9, and 'Hydraulics/Pore pressure' can drain it with "
                        "a segment.");
      prm.declare_entry("Material id",
                        "0",
                        dealii::Patterns::Anything(),
                        "The material of each point: a muparser expression of x, y (and z) whose "
                        "value is 0, 1, ... (one less than the number of 'Material/Effective "
                        "stress model' entries), e.g. 'y > 6 ? 1 : 0'. Material k uses the k-th "
                        "effective-stress model.");
      prm.declare_entry("Initial temperature",
                        "0",
                        dealii::Patterns::Anything(),
                        "Initial temperature (C): a muparser expression of x, y (and z).");
      prm.declare_entry("Initial pore pressure",
                        "0",
                        dealii::Patterns::Anything(),
                        "Initial pore pressure p (Pa, compression positive): an expression of x, "
                        "y.");
      prm.declare_entry("Initial effective stress",
                        "0, 0, 0",
                        dealii::Patterns::Anything(),
                        "Initial effective stress (Pa, tension positive): the expressions of "
                        "sigma'_xx, sigma'_yy, sigma'_xy of x, y, separated by commas.");
      prm.declare_entry("Shape functions",
                        "GIMP",
                        dealii::Patterns::Selection("GIMP|standard"),
                        "Particle-grid weights: GIMP (shape functions averaged over each point's "
                        "domain, Eq. 21; smooth when points cross cells) or standard MPM (the "
                        "shape functions at the point).");
      prm.leave_subsection();
    }


    void
    MaterialPointParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Material points");
      points_per_direction  = prm.get_integer("Points per cell direction");
      region                = prm.get("Region");
      material_id           = prm.get("Material id");
      initial_temperature   = prm.get("Initial temperature");
      initial_pore_pressure = prm.get("Initial pore pressure");
      gimp                  = prm.get("Shape functions") == "GIMP";
      initial_stress =
          dealii::Utilities::split_string_list(prm.get("Initial effective stress"), ',');
      if (initial_stress.size() != 3)
        throw InputError("Entry 'Material points/Initial effective stress' = '" +
                         prm.get("Initial effective stress") +
                         "': give three expressions sigma'_xx, sigma'_yy, sigma'_xy separated by "
                         "commas.");
      prm.leave_subsection();
    }
  } // namespace mpm
} // namespace frost
