#pragma once

#include <mpi.h>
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

namespace frost
{
  /**
   * Collective. Throws InputError on every rank with the message @p error of the first rank whose
   * @p error is not empty; does nothing if all are empty. For checks that only some ranks can
   * make: a rank that threw alone would leave the others waiting.
   */
  void
  throw_on_every_rank(const std::string &error, MPI_Comm comm);
} // namespace frost

namespace frost
{
  /**
   * A run that stopped on purpose before its end: a signal or an RVE failure with the action
   * 'stop' (after writing a checkpoint), or a state that is not finite (no checkpoint: it would
   * hold the NaN). The message says why and how to go on; the executable prints it once and
   * exits with @p exit_code.
   */
  class RunStopped : public std::runtime_error
  {
  public:
    RunStopped(const std::string &message, int exit_code)
        : std::runtime_error(message)
        , exit_code(exit_code)
    {
    }
    int exit_code;
  };
} // namespace frost
