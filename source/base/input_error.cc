#include <frost/base/input_error.h>

#include <deal.II/base/mpi.h>

namespace frost
{
  void
  throw_on_every_rank(const std::string &error, MPI_Comm comm)
  {
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const unsigned int first   = dealii::Utilities::MPI::min(
        error.empty() ? n_ranks : dealii::Utilities::MPI::this_mpi_process(comm),
        comm);
    if (first < n_ranks)
      throw InputError(dealii::Utilities::MPI::broadcast(comm, error, first));
  }
} // namespace frost
