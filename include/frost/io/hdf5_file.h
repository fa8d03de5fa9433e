#pragma once

#include <frost/base/columns.h>

#include <cstdint>
#include <mpi.h>
#include <string>
#include <vector>

namespace frost
{
  namespace hdf5
  {
    /// An HDF5 identifier (hid_t, 64-bit since HDF5 1.10), so that hdf5.h stays out of headers.
    using Id = std::int64_t;

    /// How columns are stored: chunked always, compressed (shuffle + deflate) if @p deflate > 0.
    struct StorageOptions
    {
      /// 0: no compression; 1 to 9: zlib level.
      unsigned int deflate = 0;
    };

    /**
     * Closes every HDF5 object still open while MPI is up: HDF5's own exit handler would close
     * them after MPI_Finalize, through MPI-IO. frost's main calls this on the way out.
     */
    void
    close_library();


    /**
     * An HDF5 file opened on every rank of a communicator with the MPI-IO driver (parallel HDF5),
     * the file a checkpoint's state and a run's records are written to. Every member is
     * collective. Paths name datasets and groups from the root ("points/T"); groups on the way
     * are created as needed.
     *
     * As a ColumnWriter, each column becomes one chunked dataset of shape [rows] or [rows,
     * columns] holding the rows of all ranks, rank after rank, with the attribute rows_per_rank;
     * each rank writes its own rows in one collective call. As a ColumnReader, each rank reads
     * back its rows. Every failure of the HDF5 library throws std::runtime_error naming the file,
     * the object and the operation (HDF5's own error printing is switched off).
     */
    class File
        : public ColumnWriter
        , public ColumnReader
    {
    public:
      enum class Mode
      {
        create,   ///< a new file (an existing one is replaced)
        read_only ///< an existing file
      };

      File(const std::string &filename, Mode mode, MPI_Comm comm, StorageOptions options = {});
      ~File() override;
      File(const File &) = delete;
      File &
      operator=(const File &) = delete;

      /// Flushes the file to disk and closes it; throws if that fails (the destructor does not).
      void
      close();

      const std::string &
      name() const
      {
        return filename;
      }

      /// @name Attributes of a group or dataset @p object ("" or "/" for the root)
      /// @{
      void
      set_attribute(const std::string &object, const std::string &name, const std::string &value);
      void
      set_attribute(const std::string &object, const std::string &name, double value);
      void
      set_attribute(const std::string &object, const std::string &name, std::uint64_t value);
      void
      set_attribute(const std::string                &object,
                    const std::string                &name,
                    const std::vector<std::uint64_t> &value);

      bool
      has_attribute(const std::string &object, const std::string &name);
      std::string
      string_attribute(const std::string &object, const std::string &name);
      double
      double_attribute(const std::string &object, const std::string &name);
      std::uint64_t
      uint_attribute(const std::string &object, const std::string &name);
      /// @}

      /// Whether a dataset or group @p path exists.
      bool
      exists(const std::string &path);

      /**
       * A dataset of @p n_rows rows written by rank 0 alone (a probe's records, a snapshot), with
       * @p column_names as its attribute "columns" (comma-separated). Collective; only rank 0's
       * @p values are written.
       */
      void
      write_table(const std::string &path,
                  const std::string &column_names,
                  unsigned int       n_columns,
                  const double      *values,
                  std::size_t        n_rows);

      /// @name ColumnWriter
      /// @{
      void
      write(const std::string &name,
            const double      *values,
            std::size_t        n_rows,
            unsigned int       n_columns) override;
      void
      write(const std::string   &name,
            const std::uint64_t *values,
            std::size_t          n_rows,
            unsigned int         n_columns) override;
      void
      write(const std::string   &name,
            const std::uint32_t *values,
            std::size_t          n_rows,
            unsigned int         n_columns) override;
      void
      write(const std::string  &name,
            const std::int32_t *values,
            std::size_t         n_rows,
            unsigned int        n_columns) override;
      void
      write(const std::string &name,
            const char        *values,
            std::size_t        n_rows,
            unsigned int       n_columns) override;
      void
      unit(const std::string &name, const std::string &unit) override;
      using ColumnWriter::write;
      /// @}

      /// @name ColumnReader
      /// @{
      std::size_t
      rows(const std::string &name) override;
      void
      read(const std::string &name,
           double            *values,
           std::size_t        n_rows,
           unsigned int       n_columns) override;
      void
      read(const std::string &name,
           std::uint64_t     *values,
           std::size_t        n_rows,
           unsigned int       n_columns) override;
      void
      read(const std::string &name,
           std::uint32_t     *values,
           std::size_t        n_rows,
           unsigned int       n_columns) override;
      void
      read(const std::string &name,
           std::int32_t      *values,
           std::size_t        n_rows,
           unsigned int       n_columns) override;
      void
      read(const std::string &name,
           char              *values,
           std::size_t        n_rows,
           unsigned int       n_columns) override;
      using ColumnReader::read;
      /// @}

    private:
      template <typename T>
      void
      write_column(const std::string &name,
                   const T           *values,
                   std::size_t        n_rows,
                   unsigned int       n_columns);
      template <typename T>
      void
      read_column(const std::string &name, T *values, std::size_t n_rows, unsigned int n_columns);

      /// rows_per_rank of dataset @p name, checked against this communicator.
      std::vector<std::uint64_t>
      rows_per_rank(const std::string &name);

      /// Whether @p ok holds on every rank of the file's communicator (collective).
      bool
      on_every_rank(bool ok) const;

      [[noreturn]] void
      fail(const std::string &what, const std::string &object) const;

      /// Frees the space of a file being written that failed, so that closing it can succeed.
      void
      release_failed_file() const;

      std::string    filename;
      Mode           mode;
      MPI_Comm       comm;
      unsigned int   rank = 0, n_ranks = 1;
      StorageOptions options;
      Id             file = -1;
      /// Whether an operation failed (see release_failed_file()).
      mutable bool failed = false;
    };
  } // namespace hdf5
} // namespace frost
