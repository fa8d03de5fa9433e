#include <frost/base/input_error.h>

#include <deal.II/base/mpi.h>

#include <cerrno>
#include <cstring>
#include <ostream>

namespace frost
{
  std::string
  first_message(const std::string &message, MPI_Comm comm)
  {
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const unsigned int first   = dealii::Utilities::MPI::min(
        message.empty() ? n_ranks : dealii::Utilities::MPI::this_mpi_process(comm),
        comm);
    return first < n_ranks ? dealii::Utilities::MPI::broadcast(comm, message, first) : "";
  }


  void
  throw_on_every_rank(const std::string &error, MPI_Comm comm)
  {
    const std::string first = first_message(error, comm);
    if (!first.empty())
      throw InputError(first);
  }


  std::string
  write_failure(std::ostream &out, const std::string &file)
  {
    out.flush();
    if (out)
      return "";
    // The stream does not keep the reason; the failed write() left it in errno.
    const int reason = errno;
    return "cannot write '" + file + "'" +
           (reason != 0 ? ": " + std::string(std::strerror(reason)) : "");
  }


  void
  throw_write_error_on_every_rank(const std::string &error, MPI_Comm comm)
  {
    const std::string first = first_message(error, comm);
    if (!first.empty())
      throw WriteError(first);
  }
} // namespace frost
