#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace frost
{
  /**
   * Named columns of a distributed state, for a checkpoint that a user can read field by field
   * (io/hdf5_file.h writes them as datasets). Each rank gives its own rows; the rows of all ranks
   * are stored one after the other, rank by rank, and a rank reads back the rows it wrote.
   * Every call is collective: all ranks call the same names in the same order, with their own
   * numbers of rows (possibly none). A column has @p n_columns values per row, row by row.
   *
   * This interface is all a model needs to save its state, so that the physics and coupling
   * layers do not depend on HDF5.
   */
  class ColumnWriter
  {
  public:
    virtual ~ColumnWriter() = default;

    virtual void
    write(const std::string &name,
          const double      *values,
          std::size_t        n_rows,
          unsigned int       n_columns) = 0;
    virtual void
    write(const std::string   &name,
          const std::uint64_t *values,
          std::size_t          n_rows,
          unsigned int         n_columns) = 0;
    virtual void
    write(const std::string   &name,
          const std::uint32_t *values,
          std::size_t          n_rows,
          unsigned int         n_columns) = 0;
    virtual void
    write(const std::string  &name,
          const std::int32_t *values,
          std::size_t         n_rows,
          unsigned int        n_columns) = 0;
    /// Bytes (a state without fields of its own, stored as it serializes).
    virtual void
    write(const std::string &name,
          const char        *values,
          std::size_t        n_rows,
          unsigned int       n_columns) = 0;

    /// Records the unit of column @p name (an attribute for the reader, not read back).
    virtual void
    unit(const std::string &name, const std::string &unit) = 0;

    template <typename T>
    void
    write(const std::string &name, const std::vector<T> &values, const unsigned int n_columns = 1)
    {
      write(name, values.data(), values.size() / n_columns, n_columns);
    }

    /// Bytes as a column of one byte per row.
    void
    write(const std::string &name, const std::string &bytes, const unsigned int n_columns)
    {
      write(name, bytes.data(), bytes.size() / n_columns, n_columns);
    }
  };


  /**
   * Reads back what ColumnWriter wrote, on the same number of ranks. Throws std::runtime_error
   * naming the column if it is missing or of another shape or type.
   */
  class ColumnReader
  {
  public:
    virtual ~ColumnReader() = default;

    /// The number of this rank's rows of column @p name.
    virtual std::size_t
    rows(const std::string &name) = 0;

    virtual void
    read(const std::string &name, double *values, std::size_t n_rows, unsigned int n_columns) = 0;
    virtual void
    read(const std::string &name,
         std::uint64_t     *values,
         std::size_t        n_rows,
         unsigned int       n_columns) = 0;
    virtual void
    read(const std::string &name,
         std::uint32_t     *values,
         std::size_t        n_rows,
         unsigned int       n_columns) = 0;
    virtual void
    read(const std::string &name,
         std::int32_t      *values,
         std::size_t        n_rows,
         unsigned int       n_columns) = 0;
    virtual void
    read(const std::string &name, char *values, std::size_t n_rows, unsigned int n_columns) = 0;

    /// This rank's rows of column @p name, all of them.
    template <typename T>
    std::vector<T>
    read(const std::string &name, const unsigned int n_columns = 1)
    {
      std::vector<T> values(rows(name) * n_columns);
      read(name, values.data(), values.size() / n_columns, n_columns);
      return values;
    }
  };
} // namespace frost
