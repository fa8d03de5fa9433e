#pragma once

#include <iosfwd>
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
  /// Collective: the non-empty @p message of the lowest rank that has one, on every rank; ""
  /// if no rank has one.
  std::string
  first_message(const std::string &message, MPI_Comm comm);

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

namespace frost
{
  /**
   * Results or a checkpoint that could not be written (a full disk, a file system gone
   * read-only). The message names the file and the system's reason, and what was kept; the
   * executable prints it once and exits with status 5. Thrown on every rank: what rank 0 alone
   * writes is checked collectively (throw_write_error_on_every_rank()).
   */
  class WriteError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace frost

namespace frost
{
  /// Flushes @p out and returns "" if everything written to it reached @p file, else a message
  /// naming the file and the system's reason (for a WriteError).
  std::string
  write_failure(std::ostream &out, const std::string &file);

  /// Collective: throws WriteError on every rank with the first rank's non-empty @p error.
  void
  throw_write_error_on_every_rank(const std::string &error, MPI_Comm comm);
} // namespace frost
