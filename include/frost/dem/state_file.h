#pragma once

#include <frost/dem/rve_state.h>

#include <array>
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

    /**
     * @name The fields of a state, listed once
     * The binary format (serialize_state()) and the columns of a checkpoint (state_columns.h)
     * both walk these lists, so a field added here reaches both.
     */
    /// @{
    /// The contact parameters, in the order they are stored.
    std::array<double *, 18>
    parameter_fields(ContactParameters &p);
    /// The per-grain arrays with their names and units.
    struct GrainField
    {
      const char         *name, *unit;
      std::vector<double> Grains::*member;
    };
    extern const std::array<GrainField, 13> grain_fields;
    /// The names of parameter_fields(), in that order.
    extern const std::array<const char *, 18> parameter_names;
    /// @}

    /// Why @p state cannot be one a run of Frost wrote (inconsistent lengths, a value that is
    /// not finite or out of range, unsorted contacts), or "" if it can.
    std::string
    state_defect(const RveState &state);

    /// Writes the state to @p filename atomically (a temporary file renamed into place).
    void
    save_state(const RveState &state, const std::string &filename);

    RveState
    load_state(const std::string &filename);
  } // namespace dem
} // namespace frost
