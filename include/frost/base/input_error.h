#pragma once

#include <stdexcept>
#include <string>

namespace frost
{
  /**
   * The one exception type for bad user input (parameter file, expression, mesh, packing or
   * restart file). Its message is complete and meant for the user as it stands: the executable
   * prints it once (on rank 0) and exits with status 1, before any output is written.
   */
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message)
        : std::runtime_error(message)
    {
    }
  };
} // namespace frost
