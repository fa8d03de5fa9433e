#pragma once

#include <frost/dem/rve_state.h>

#include <stdexcept>
#include <string>

namespace frost
{
  namespace dem
  {
    /// A state file that cannot be read: missing, truncated, corrupted, foreign or of an unknown
    /// version. The message names the file and the reason.
    class StateFileError : public std::runtime_error
    {
    public:
      using std::runtime_error::runtime_error;
    };

    /// Version of the binary RVE state format written by save_state().
    constexpr std::uint32_t state_file_version = 3;

    /// 64-bit FNV-1a hash of @p n bytes: the checksum of Frost's binary files. Passing the hash
    /// of earlier bytes as @p hash continues it, so that data in pieces hashes as if contiguous.
    std::uint64_t
    fnv1a(const char *data, std::size_t n, std::uint64_t hash = 1469598103934665603ull);

    /// The complete state in Frost's versioned binary format (with a checksum).
    std::string
    serialize_state(const RveState &state);

    /// Inverse of serialize_state(); @p source names the data in error messages.
    RveState
    deserialize_state(const std::string &bytes, const std::string &source);

    /// Writes the state to @p filename atomically (a temporary file renamed into place).
    void
    save_state(const RveState &state, const std::string &filename);

    RveState
    load_state(const std::string &filename);
  } // namespace dem
} // namespace frost
