#pragma once

#include <cstdint>
#include <mpi.h>
#include <string>
#include <string_view>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  /// Subsection "Checkpoint": when a scene writes its whole state, and where a run restarts from.
  struct CheckpointParameters
  {
    /// Write a checkpoint every this many steps (0: only on SIGINT/SIGTERM and RVE failure).
    unsigned int interval = 0;
    /// Directory of a checkpoint to continue from ("" = start afresh).
    std::string restart_from;

    static void
    declare_parameters(dealii::ParameterHandler &prm);
    void
    parse_parameters(dealii::ParameterHandler &prm);
  };

  /**
   * The on-disk checkpoint: a directory with header.bin (written by rank 0: what every rank must
   * agree on) and rank-NNNN.bin (one per rank: its material points and RVEs). Every file carries a
   * signature, the format version, the checkpoint's step, its length and an FNV-1a checksum, so
   * that a truncated, corrupted, foreign or mixed checkpoint is refused before anything is read.
   *
   * Writing is atomic: the files go to DIR.tmp, which replaces DIR only once every rank has
   * written and synced its file; a crash while writing leaves the previous DIR intact (after a
   * crash between the two renames it is DIR.old).
   */
  namespace checkpoint
  {
    constexpr std::uint32_t format_version = 1;

    /// Writes @p header (rank 0's; ignored elsewhere) and this rank's part to @p directory
    /// (collective). @p step stamps every file. The part is the concatenation of @p part_pieces,
    /// written one after the other: a part of a gigabyte (the RVEs of a paper case) is never
    /// copied into one buffer.
    void
    write(const std::string                   &directory,
          MPI_Comm                             comm,
          std::uint64_t                        step,
          const std::string                   &header,
          const std::vector<std::string_view> &part_pieces);

    struct Contents
    {
      std::uint64_t step = 0;
      std::string   header, part;
    };

    /**
     * Reads and verifies the checkpoint in @p directory (collective): the header on every rank
     * and this rank's part. Throws frost::InputError naming the file and the reason if anything
     * is missing, truncated, corrupted, of another format version, from another step, or written
     * by another number of ranks. Each file is read into one buffer, which becomes the part.
     */
    Contents
    read(const std::string &directory, MPI_Comm comm);
  } // namespace checkpoint
} // namespace frost
