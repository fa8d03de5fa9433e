#pragma once

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  namespace mpm
  {
    /**
     * Subsection "Material points": where material points are generated and their initial state.
     */
    struct MaterialPointParameters
    {
      unsigned int points_per_direction = 2;
      std::string  region               = "1";
      /// The material of each point (an expression of x, y with integer values 0, 1, ...).
      std::string material_id           = "0";
      std::string initial_temperature   = "0";
      std::string initial_pore_pressure = "0";
      /// xx, yy, xy (2D) expressions of the initial effective stress (Pa, tension positive).
      std::vector<std::string> initial_stress;
      bool                     gimp = true; ///< GIMP (Eq. 21) or standard MPM weights

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace mpm
} // namespace frost
