#pragma once

#include <ostream>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  enum class ReferenceFormat
  {
    prm,     ///< a valid parameter file: every entry at its default, documented in comments
    markdown ///< the user-guide reference (doc/parameters.md): one table per subsection
  };

  /**
   * Writes every declared entry of @p prm with its default value, what it allows (the pattern)
   * and its documentation.
   */
  void
  print_parameter_reference(const dealii::ParameterHandler &prm,
                            std::ostream                   &out,
                            ReferenceFormat                 format);
} // namespace frost
