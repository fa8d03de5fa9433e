#pragma once

#include <frost/base/input_error.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <mpi.h>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  /// How a checkpoint stores the points' and the models' states (doc/checkpoints.md).
  enum class CheckpointFormat
  {
    /// state.h5: one HDF5 file for all ranks, a chunked dataset per field.
    hdf5,
    /// rank-NNNN.bin: one file per rank in Frost's own framing (the format before HDF5).
    binary
  };

  /// Subsection "Checkpoint": when a scene writes its whole state, and where a run restarts from.
  struct CheckpointParameters
  {
    CheckpointFormat format = CheckpointFormat::hdf5;
    /// zlib level of the HDF5 datasets (0: none).
    unsigned int compression = 0;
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
   * agree on) and the state of the points and RVEs: state.h5 (Format = hdf5, one file for all
   * ranks, listed in files.bin) or rank-NNNN.bin (Format = binary, one per rank). Every file
   * carries a signature, the format version, the checkpoint's step, its length and an FNV-1a
   * checksum, so that a truncated, corrupted, foreign or mixed checkpoint is refused before
   * anything is read.
   *
   * Writing is atomic: the files go to DIR.tmp, which replaces DIR only once every rank has
   * written and synced its file; a crash while writing leaves the previous DIR intact (after a
   * crash between the two renames it is DIR.old).
   *
   * Files written by others (state.h5, written through the HDF5 library, and the forest:
   * deal.II's own save() of the triangulation, with the points attached to its cells when it is
   * adapted) are listed in files.bin, written by rank 0 in the same
   * framing with each file's size and FNV-1a checksum, so that they are verified before deal.II
   * or p4est reads them.
   */
  namespace checkpoint
  {
    /// 2: the points carry their model history (issue 18: 6 more properties in 2D).
    /// 3: the header holds the adaptive refinement's counters; files.bin lists the files of an
    /// adapted forest.
    constexpr std::uint32_t format_version = 3;
    /// The layout of an HDF5 checkpoint's state.h5 (doc/checkpoints.md), its attribute
    /// layout_version.
    constexpr std::uint64_t hdf5_layout_version = 1;

    /**
     * Writes @p header (rank 0's; ignored elsewhere) and this rank's part to @p directory
     * (collective). @p step stamps every file. The part is the concatenation of @p part_pieces,
     * written one after the other: a part of a gigabyte (the RVEs of a paper case) is never
     * copied into one buffer. @p write_files, if given, is called on every rank with the
     * temporary directory once the parts are on disk and writes further files there (the
     * forest); they are synced, listed with their checksums in files.bin and replace the previous
     * checkpoint's with the rest. With no @p part_pieces at all, no rank file is written: the
     * ranks' state is in those further files (an HDF5 checkpoint's state.h5).
     */
    void
    write(const std::string                              &directory,
          MPI_Comm                                        comm,
          std::uint64_t                                   step,
          const std::string                              &header,
          const std::vector<std::string_view>            &part_pieces,
          const std::function<void(const std::string &)> &write_files = {});

    struct Contents
    {
      std::uint64_t step = 0;
      std::string   header, part;
      /// The further files (files.bin), verified: their names, sorted. If they include
      /// state.h5, the ranks' state is there and @p part is empty.
      std::vector<std::string> files;
      /// The directory read: the one asked for, or its DIR.tmp or DIR.old after a kill in the
      /// middle of replacing it (write()).
      std::string directory;
    };

    /**
     * Reads and verifies the checkpoint in @p directory (collective): the header on every rank,
     * this rank's part and, on rank 0, the further files listed in files.bin. Throws
     * frost::InputError naming the file and the reason if anything is missing, truncated,
     * corrupted, of another format version, from another step, or written by another number of
     * ranks. Each file is read into one buffer, which becomes the part. If @p directory has no
     * header because a run was killed between write()'s two renames (on a file system without
     * an atomic exchange), the complete DIRECTORY.tmp, or else DIRECTORY.old, is read instead.
     */
    Contents
    read(const std::string &directory, MPI_Comm comm);

    /**
     * @name The layout of a checkpoint's contents
     * Each record below lists its fields once, in walk(); Writer appends them and Reader reads
     * them back in that order, so the two cannot drift apart. A trivially copyable value is
     * stored as its bytes; a string or a vector as a 64-bit count and its contents; a fixed
     * number of values (values()) as they are.
     */
    /// @{
    class Writer
    {
    public:
      /// Writes a count of records (Reader::record_count reads it back).
      void
      record_count(std::uint64_t &n, std::size_t)
      {
        (*this)(n);
      }

      template <typename T>
      void
      operator()(const T &value)
      {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes.append(reinterpret_cast<const char *>(&value), sizeof(T));
      }

      void
      operator()(const std::string &value)
      {
        (*this)(static_cast<std::uint64_t>(value.size()));
        bytes += value;
      }

      template <typename T>
      void
      operator()(const std::vector<T> &value)
      {
        (*this)(static_cast<std::uint64_t>(value.size()));
        values(value.data(), value.size());
      }

      template <typename T>
      void
      values(const T *value, const std::size_t n)
      {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes.append(reinterpret_cast<const char *>(value), n * sizeof(T));
      }

      std::string bytes;
    };

    /// Reads what Writer wrote. Reading past the end is refused (InputError), so a record of
    /// another layout cannot be read as garbage.
    class Reader
    {
    public:
      explicit Reader(const std::string &bytes, const std::size_t position = 0)
          : bytes(bytes)
          , pos(position)
      {
      }

      template <typename T>
      void
      operator()(T &value)
      {
        values(&value, 1);
      }

      void
      operator()(std::string &value)
      {
        const std::size_t n = count(1);
        value.assign(bytes, pos, n);
        pos += n;
      }

      template <typename T>
      void
      operator()(std::vector<T> &value)
      {
        value.resize(count(sizeof(T)));
        values(value.data(), value.size());
      }

      template <typename T>
      void
      values(T *value, const std::size_t n)
      {
        static_assert(std::is_trivially_copyable_v<T>);
        if (n * sizeof(T) > bytes.size() - pos)
          malformed();
        if (n > 0)
          std::memcpy(static_cast<void *>(value), bytes.data() + pos, n * sizeof(T));
        pos += n * sizeof(T);
      }

      /// Reads a count of records stored in at least @p record_size bytes each, refusing one that
      /// cannot fit in what is left.
      void
      record_count(std::uint64_t &n, const std::size_t record_size)
      {
        n = count(record_size);
      }

      /// Where the next field starts.
      std::size_t
      position() const
      {
        return pos;
      }

      [[noreturn]] static void
      malformed()
      {
        throw InputError("Checkpoint/Restart from: the checkpoint's contents are malformed.");
      }

    private:
      /// A 64-bit count of items of @p size bytes that fit in what is left.
      std::size_t
      count(const std::size_t size)
      {
        std::uint64_t n = 0;
        values(&n, 1);
        if (n > (bytes.size() - pos) / size)
          malformed();
        return n;
      }

      const std::string &bytes;
      std::size_t        pos;
    };

    /// Rank 0's header of a scene's checkpoint: what every rank must agree on.
    struct SceneHeader
    {
      /// Every entry of the subsections the state depends on (see Scene).
      std::string   signature;
      double        time = 0, next_output = 0, next_probe = 0;
      double        initial_heat = 0, initial_grain_mass = 0;
      std::uint64_t step = 0, next_snapshot = 0, n_points = 0;
      /// The adaptive refinement's counters (adaptations, most cells, most points; zeros
      /// without it). Its forest and points are files of their own (files.bin).
      std::array<std::uint64_t, 3> adaptive{};
      /// The ids of the probed points, in the order of the probes.
      std::vector<std::uint64_t> probe_ids;
      /// probes.csv and rves.csv as written so far, and the VTU counter and .pvd records.
      std::string probe_rows, rve_rows, output_records;

      template <class Archive>
      void
      walk(Archive &a)
      {
        a(signature);
        for (double *v : {&time, &next_output, &next_probe, &initial_heat, &initial_grain_mass})
          a(*v);
        for (std::uint64_t *v : {&step, &next_snapshot, &n_points})
          a(*v);
        a.values(adaptive.data(), adaptive.size());
        a(probe_ids);
        a(probe_rows);
        a(rve_rows);
        a(output_records);
      }
    };

    /**
     * One material point in a rank's part: id, location, reference location, the binary id of
     * its cell and all @p n_properties properties. The part is the number of points, their
     * records, the hydro-mechanics' state (a string) and the size of the RVE pool's state, which
     * follows as a piece of its own.
     */
    template <int dim, typename CellBinary>
    struct PointRecord
    {
      std::uint64_t           id = 0;
      std::array<double, dim> location{}, reference_location{};
      CellBinary              cell{};
      /// All properties of the point's layout, stored without a count.
      std::vector<double> properties;

      template <class Archive>
      void
      walk(Archive &a)
      {
        a(id);
        a.values(location.data(), dim);
        a.values(reference_location.data(), dim);
        a(cell);
        a.values(properties.data(), properties.size());
      }
    };


    /**
     * A rank's part of a checkpoint: its points, the hydro-mechanics' state (the drained nodes'
     * last pressures) and the size of the effective-stress models' states. Those follow the part
     * as a piece of their own, so that the RVEs of a paper case (about a gigabyte) are never copied
     * into the part's buffer.
     */
    template <int dim, typename CellBinary>
    struct RankPart
    {
      /// Properties of each point (the layout's; not stored).
      std::size_t                               n_properties = 0;
      std::vector<PointRecord<dim, CellBinary>> points;
      std::string                               hydro_mechanics;
      std::uint64_t                             model_state_size = 0;

      template <class Archive>
      void
      walk(Archive &a)
      {
        std::uint64_t n = points.size();
        a.record_count(n,
                       sizeof(std::uint64_t) + 2 * dim * sizeof(double) + sizeof(CellBinary) +
                           n_properties * sizeof(double));
        points.resize(n);
        for (auto &point : points)
        {
          point.properties.resize(n_properties);
          point.walk(a);
        }
        a(hydro_mechanics);
        a(model_state_size);
      }
    };
    /// @}
  } // namespace checkpoint
} // namespace frost
