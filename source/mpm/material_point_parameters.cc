#include <frost/mpm/material_point_parameters.h>

#include <deal.II/base/parameter_handler.h>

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
                        "z) that is positive inside the material, e.g. 'y < 0.5'.");
      prm.declare_entry("Initial temperature",
                        "0",
                        dealii::Patterns::Anything(),
                        "Initial temperature (C): a muparser expression of x, y (and z).");
      prm.leave_subsection();
    }


    void
    MaterialPointParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Material points");
      points_per_direction = prm.get_integer("Points per cell direction");
      region               = prm.get("Region");
      initial_temperature  = prm.get("Initial temperature");
      prm.leave_subsection();
    }
  } // namespace mpm
} // namespace frost
