#pragma once

#include <string>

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
      std::string  initial_temperature  = "0";

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace mpm
} // namespace frost
