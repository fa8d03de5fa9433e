#pragma once

#include <string>
#include <vector>

namespace frost
{
  namespace mpm
  {
    /**
     * A named field of a material point's property array (PropertyLayout): what the field output
     * and the HDF5 checkpoint call it. Every property belongs to exactly one field.
     */
    struct PropertyField
    {
      std::string  name;
      unsigned int first, n_components;
      std::string  unit;
      /// Written as one vector field (a vector of dim components).
      bool is_vector = false;
      /// Written as separate scalars with these names (the symmetric tensors: sxx, syy, sxy).
      std::vector<std::string> component_names;
      /// Part of the field output (the others are the models' bookkeeping, in checkpoints only).
      bool in_output = true;
    };

    /// All fields of PropertyLayout<dim>, in the order of their properties.
    template <int dim>
    const std::vector<PropertyField> &
    property_fields();
  } // namespace mpm
} // namespace frost
