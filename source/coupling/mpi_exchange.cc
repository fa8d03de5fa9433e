#include <frost/coupling/mpi_exchange.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <climits>

namespace frost
{
  namespace coupling
  {
    std::vector<std::string>
    exchange_bytes(MPI_Comm comm, std::vector<std::string> &&send)
    {
      const int n = dealii::Utilities::MPI::n_mpi_processes(comm);
      AssertDimension(send.size(), static_cast<std::size_t>(n));
      if (n == 1)
        return std::move(send);
      std::vector<int> send_counts(n), recv_counts(n), send_offsets(n + 1, 0),
          recv_offsets(n + 1, 0);
      for (int r = 0; r < n; ++r)
      {
        AssertThrow(send[r].size() < static_cast<std::size_t>(INT_MAX),
                    dealii::ExcMessage("An RVE exchange message exceeds 2 GB."));
        send_counts[r]      = static_cast<int>(send[r].size());
        send_offsets[r + 1] = send_offsets[r] + send_counts[r];
      }
      int ierr = MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm);
      AssertThrowMPI(ierr);
      for (int r = 0; r < n; ++r)
        recv_offsets[r + 1] = recv_offsets[r] + recv_counts[r];
      std::string out, in(recv_offsets[n], '\0');
      out.reserve(send_offsets[n]);
      for (const auto &s : send)
        out += s;
      ierr = MPI_Alltoallv(out.data(),
                           send_counts.data(),
                           send_offsets.data(),
                           MPI_CHAR,
                           in.data(),
                           recv_counts.data(),
                           recv_offsets.data(),
                           MPI_CHAR,
                           comm);
      AssertThrowMPI(ierr);
      std::vector<std::string> received(n);
      for (int r = 0; r < n; ++r)
        received[r] = in.substr(recv_offsets[r], recv_counts[r]);
      return received;
    }

    std::vector<std::string>
    all_gather_bytes(MPI_Comm comm, const std::string &local)
    {
      const int n = dealii::Utilities::MPI::n_mpi_processes(comm);
      if (n == 1)
        return {local};
      AssertThrow(local.size() < static_cast<std::size_t>(INT_MAX),
                  dealii::ExcMessage("An RVE gather message exceeds 2 GB."));
      int              size = static_cast<int>(local.size());
      std::vector<int> sizes(n), offsets(n + 1, 0);
      int              ierr = MPI_Allgather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, comm);
      AssertThrowMPI(ierr);
      for (int r = 0; r < n; ++r)
        offsets[r + 1] = offsets[r] + sizes[r];
      std::string all(offsets[n], '\0');
      ierr = MPI_Allgatherv(local.data(),
                            size,
                            MPI_CHAR,
                            all.data(),
                            sizes.data(),
                            offsets.data(),
                            MPI_CHAR,
                            comm);
      AssertThrowMPI(ierr);
      std::vector<std::string> parts(n);
      for (int r = 0; r < n; ++r)
        parts[r] = all.substr(offsets[r], sizes[r]);
      return parts;
    }
  } // namespace coupling
} // namespace frost
