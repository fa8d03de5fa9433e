#pragma once

#include <cstring>
#include <mpi.h>
#include <string>
#include <type_traits>
#include <vector>

namespace frost
{
  namespace coupling
  {
    /**
     * Sends send[r] to rank r and returns what every rank sent here, indexed by the source
     * (collective; one MPI_Alltoall of sizes and one MPI_Alltoallv). On one rank it only moves the
     * buffer.
     */
    std::vector<std::string>
    exchange_bytes(MPI_Comm comm, std::vector<std::string> &&send);

    /// The bytes of every rank, indexed by rank (collective).
    std::vector<std::string>
    all_gather_bytes(MPI_Comm comm, const std::string &local);

    /// The concatenation over ranks (in rank order) of the trivially copyable @p local
    /// (collective).
    template <typename T>
    std::vector<T>
    all_gather_concatenated(MPI_Comm comm, const std::vector<T> &local)
    {
      static_assert(std::is_trivially_copyable_v<T>);
      const std::string bytes(reinterpret_cast<const char *>(local.data()),
                              local.size() * sizeof(T));
      std::vector<T>    all;
      for (const auto &part : all_gather_bytes(comm, bytes))
      {
        const std::size_t n0 = all.size();
        all.resize(n0 + part.size() / sizeof(T));
        if (!part.empty())
          std::memcpy(static_cast<void *>(all.data() + n0), part.data(), part.size());
      }
      return all;
    }

    /// Appends the bytes of a trivially copyable value.
    template <typename T>
    void
    put(std::string &buffer, const T &value)
    {
      static_assert(std::is_trivially_copyable_v<T>);
      buffer.append(reinterpret_cast<const char *>(&value), sizeof(T));
    }

    /// Reads a trivially copyable value at @p pos and advances it.
    template <typename T>
    T
    get(const std::string &buffer, std::size_t &pos)
    {
      static_assert(std::is_trivially_copyable_v<T>);
      T value;
      std::memcpy(&value, buffer.data() + pos, sizeof(T));
      pos += sizeof(T);
      return value;
    }
  } // namespace coupling
} // namespace frost
