#include <frost/io/hdf5_file.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <hdf5.h>
#include <stdexcept>
#include <type_traits>
#include <unistd.h>

namespace frost
{
  namespace hdf5
  {
    static_assert(sizeof(hid_t) == sizeof(Id), "hdf5::Id must hold an hid_t");

    namespace
    {
      template <typename T>
      hid_t
      native_type()
      {
        if constexpr (std::is_same_v<T, double>)
          return H5T_NATIVE_DOUBLE;
        else if constexpr (std::is_same_v<T, std::uint64_t>)
          return H5T_NATIVE_UINT64;
        else if constexpr (std::is_same_v<T, std::uint32_t>)
          return H5T_NATIVE_UINT32;
        else if constexpr (std::is_same_v<T, std::int32_t>)
          return H5T_NATIVE_INT32;
        else
        {
          static_assert(std::is_same_v<T, char>);
          return H5T_NATIVE_UINT8;
        }
      }

      /// Closes an HDF5 object when it goes out of scope.
      class Handle
      {
      public:
        Handle(const hid_t id, herr_t (*closer)(hid_t))
            : id(id)
            , closer(closer)
        {
        }
        ~Handle()
        {
          if (id >= 0)
            closer(id);
        }
        Handle(const Handle &) = delete;
        Handle &
        operator=(const Handle &) = delete;
        operator hid_t() const { return id; }
        bool
        valid() const
        {
          return id >= 0;
        }

      private:
        hid_t id;
        herr_t (*closer)(hid_t);
      };

      const char *
      object_path(const std::string &object)
      {
        return object.empty() ? "/" : object.c_str();
      }

      /// A link-creation property list that creates the groups on a path.
      hid_t
      intermediate_groups()
      {
        const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
        H5Pset_create_intermediate_group(lcpl, 1);
        return lcpl;
      }

      /// The operating system's reason in HDF5's error stack (": No space left on device"), if
      /// the failure came from a system call; "" otherwise.
      std::string
      system_reason()
      {
        std::string reason;
        H5Ewalk2(
            H5E_DEFAULT,
            H5E_WALK_DOWNWARD,
            [](unsigned int, const H5E_error2_t *e, void *data) -> herr_t
            {
              // HDF5's file drivers describe a failed call as "..., error message = 'TEXT', ...".
              const std::string desc = e->desc != nullptr ? e->desc : "";
              const std::string key  = "error message = '";
              const auto        at   = desc.find(key);
              auto             &out  = *static_cast<std::string *>(data);
              if (at != std::string::npos && out.empty())
                out = ": " + desc.substr(at + key.size(),
                                         desc.find('\'', at + key.size()) - at - key.size());
              return 0;
            },
            &reason);
        return reason;
      }

      /// Why @p file cannot be written, asked of the file system when HDF5 does not say (its
      /// MPI-IO driver reports a short write without errno): a 1 MB allocation beside it, which
      /// a full disk or quota refuses. "" if the allocation succeeds.
      std::string
      space_reason(const std::string &file)
      {
        const std::string probe = file + ".probe";
        const int         fd    = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
        if (fd < 0)
          return ": " + std::string(std::strerror(errno));
        const int error = ::posix_fallocate(fd, 0, 1 << 20);
        ::close(fd);
        ::unlink(probe.c_str());
        return error != 0 ? ": " + std::string(std::strerror(error)) : std::string();
      }

      hid_t
      collective_transfer()
      {
        const hid_t dxpl = H5Pcreate(H5P_DATASET_XFER);
        H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE);
        return dxpl;
      }

      /// This rank's part of a collective transfer: its @p local rows from @p start, or nothing
      /// (a rank without rows still takes part).
      void
      select_rows(const hid_t    file_space,
                  const hid_t    memory_space,
                  const hsize_t  n_rows,
                  const hsize_t *start,
                  const hsize_t *local)
      {
        if (n_rows > 0)
          H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, local, nullptr);
        else
        {
          H5Sselect_none(file_space);
          H5Sselect_none(memory_space);
        }
      }
    } // namespace


    void
    close_library()
    {
      H5close();
    }


    File::File(const std::string   &filename,
               const Mode           mode,
               const MPI_Comm       comm,
               const StorageOptions options)
        : filename(filename)
        , mode(mode)
        , comm(comm)
        , options(options)
    {
      int r = 0, n = 1;
      MPI_Comm_rank(comm, &r);
      MPI_Comm_size(comm, &n);
      rank    = static_cast<unsigned int>(r);
      n_ranks = static_cast<unsigned int>(n);
      // Frost reports failures itself, once, with the file's name.
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
      Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
      H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
      // Object headers with checksums, and attributes larger than 64 kB (a parameter file).
      H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
      if (mode == Mode::create)
        file = H5Fcreate(filename.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
      else
        file = H5Fopen(filename.c_str(), H5F_ACC_RDONLY, fapl);
      if (file < 0)
        throw std::runtime_error("cannot " + std::string(mode == Mode::create ? "create" : "open") +
                                 " the HDF5 file '" + filename + "'");
    }


    File::~File()
    {
      if (file < 0)
        return;
      if (failed)
        release_failed_file();
      H5Fclose(file);
    }


    void
    File::release_failed_file() const
    {
      // A close flushes the metadata cache. On a full disk that fails, the file then cannot be
      // closed at all, and HDF5 1.10 crashes when it closes it at exit. The file is removed
      // anyway: emptied first, its blocks are free for the flush.
      if (mode == Mode::create)
        ::truncate(filename.c_str(), 0);
    }


    void
    File::close()
    {
      if (file < 0)
        return;
      const herr_t flushed = H5Fflush(file, H5F_SCOPE_GLOBAL);
      std::string  reason;
      if (flushed < 0)
      {
        failed = true;
        reason = system_reason();
        if (reason.empty())
          reason = space_reason(filename);
        release_failed_file();
      }
      const herr_t closed = H5Fclose(file);
      file                = -1;
      if (flushed < 0 || closed < 0)
        throw std::runtime_error("cannot write the HDF5 file '" + filename + "'" + reason);
    }


    bool
    File::on_every_rank(const bool ok) const
    {
      // A collective call that failed on one rank alone would leave the others waiting in the
      // next one: every rank learns of it and fails too.
      if (n_ranks == 1)
        return ok;
      int mine = ok ? 1 : 0, all = 0;
      MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, comm);
      return all == 1;
    }


    void
    File::fail(const std::string &what, const std::string &object) const
    {
      failed             = true;
      std::string reason = system_reason();
      if (reason.empty() && mode == Mode::create)
        reason = space_reason(filename);
      throw std::runtime_error("HDF5 file '" + filename + "': " + what + " '" + object + "'" +
                               reason);
    }


    bool
    File::exists(const std::string &path)
    {
      // Each part of the path in turn: H5Lexists fails on a path whose parent does not exist.
      std::size_t pos = 0;
      while (true)
      {
        pos                    = path.find('/', pos + 1);
        const std::string part = path.substr(0, pos);
        if (!part.empty() && H5Lexists(file, part.c_str(), H5P_DEFAULT) <= 0)
          return false;
        if (pos == std::string::npos)
          return true;
      }
    }


    void
    File::set_attribute(const std::string &object,
                        const std::string &name,
                        const std::string &value)
    {
      Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_size(type, std::max<std::size_t>(1, value.size()));
      H5Tset_strpad(type, H5T_STR_NULLPAD);
      Handle space(H5Screate(H5S_SCALAR), H5Sclose);
      if (H5Aexists_by_name(file, object_path(object), name.c_str(), H5P_DEFAULT) > 0)
        H5Adelete_by_name(file, object_path(object), name.c_str(), H5P_DEFAULT);
      Handle            attribute(H5Acreate_by_name(file,
                                         object_path(object),
                                         name.c_str(),
                                         type,
                                         space,
                                         H5P_DEFAULT,
                                         H5P_DEFAULT,
                                         H5P_DEFAULT),
                       H5Aclose);
      const std::string padded = value.empty() ? std::string(1, '\0') : value;
      if (!attribute.valid() || H5Awrite(attribute, type, padded.data()) < 0)
        fail("cannot write attribute '" + name + "' of", object_path(object));
    }


    namespace
    {
      template <typename T>
      void
      write_numeric_attribute(const hid_t        file,
                              const std::string &object,
                              const std::string &name,
                              const T           *values,
                              const hsize_t      n,
                              const bool         scalar,
                              bool              &ok)
      {
        Handle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
        if (H5Aexists_by_name(file, object_path(object), name.c_str(), H5P_DEFAULT) > 0)
          H5Adelete_by_name(file, object_path(object), name.c_str(), H5P_DEFAULT);
        Handle attribute(H5Acreate_by_name(file,
                                           object_path(object),
                                           name.c_str(),
                                           native_type<T>(),
                                           space,
                                           H5P_DEFAULT,
                                           H5P_DEFAULT,
                                           H5P_DEFAULT),
                         H5Aclose);
        ok = attribute.valid() && H5Awrite(attribute, native_type<T>(), values) >= 0;
      }
    } // namespace


    void
    File::set_attribute(const std::string &object, const std::string &name, const double value)
    {
      bool ok = false;
      write_numeric_attribute(file, object, name, &value, 1, true, ok);
      if (!ok)
        fail("cannot write attribute '" + name + "' of", object_path(object));
    }


    void
    File::set_attribute(const std::string  &object,
                        const std::string  &name,
                        const std::uint64_t value)
    {
      bool ok = false;
      write_numeric_attribute(file, object, name, &value, 1, true, ok);
      if (!ok)
        fail("cannot write attribute '" + name + "' of", object_path(object));
    }


    void
    File::set_attribute(const std::string                &object,
                        const std::string                &name,
                        const std::vector<std::uint64_t> &value)
    {
      bool                ok    = false;
      const std::uint64_t dummy = 0;
      write_numeric_attribute(file,
                              object,
                              name,
                              value.empty() ? &dummy : value.data(),
                              value.size(),
                              false,
                              ok);
      if (!ok)
        fail("cannot write attribute '" + name + "' of", object_path(object));
    }


    bool
    File::has_attribute(const std::string &object, const std::string &name)
    {
      return (object.empty() || exists(object)) &&
             H5Aexists_by_name(file, object_path(object), name.c_str(), H5P_DEFAULT) > 0;
    }


    std::string
    File::string_attribute(const std::string &object, const std::string &name)
    {
      if (!has_attribute(object, name))
        fail("has no attribute '" + name + "' on", object_path(object));
      Handle attribute(
          H5Aopen_by_name(file, object_path(object), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
          H5Aclose);
      Handle type(H5Aget_type(attribute), H5Tclose);
      if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) != 0)
        fail("attribute '" + name + "' is not a string on", object_path(object));
      std::string value(H5Tget_size(type), '\0');
      if (H5Aread(attribute, type, value.data()) < 0)
        fail("cannot read attribute '" + name + "' of", object_path(object));
      value.erase(std::find(value.begin(), value.end(), '\0'), value.end());
      return value;
    }


    namespace
    {
      template <typename T>
      T
      read_scalar_attribute(const hid_t        file,
                            const std::string &object,
                            const std::string &name,
                            bool              &ok)
      {
        T      value{};
        Handle attribute(
            H5Aopen_by_name(file, object_path(object), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
            H5Aclose);
        if (!attribute.valid())
          return value;
        Handle space(H5Aget_space(attribute), H5Sclose);
        ok = H5Sget_simple_extent_npoints(space) == 1 &&
             H5Aread(attribute, native_type<T>(), &value) >= 0;
        return value;
      }
    } // namespace


    double
    File::double_attribute(const std::string &object, const std::string &name)
    {
      bool         ok = false;
      const double value =
          has_attribute(object, name) ? read_scalar_attribute<double>(file, object, name, ok) : 0.0;
      if (!ok)
        fail("has no numeric attribute '" + name + "' on", object_path(object));
      return value;
    }


    std::uint64_t
    File::uint_attribute(const std::string &object, const std::string &name)
    {
      bool                ok    = false;
      const std::uint64_t value = has_attribute(object, name)
                                      ? read_scalar_attribute<std::uint64_t>(file, object, name, ok)
                                      : 0;
      if (!ok)
        fail("has no integer attribute '" + name + "' on", object_path(object));
      return value;
    }


    template <typename T>
    void
    File::write_column(const std::string &name,
                       const T           *values,
                       const std::size_t  n_rows,
                       const unsigned int n_columns)
    {
      std::vector<std::uint64_t> rows(n_ranks);
      const std::uint64_t        mine = n_rows;
      MPI_Allgather(&mine, 1, MPI_UINT64_T, rows.data(), 1, MPI_UINT64_T, comm);
      std::uint64_t total = 0, offset = 0;
      for (unsigned int r = 0; r < n_ranks; ++r)
      {
        if (r == rank)
          offset = total;
        total += rows[r];
      }
      const int     ndims    = n_columns == 1 ? 1 : 2;
      const hsize_t dims[2]  = {total, n_columns};
      const hsize_t local[2] = {n_rows, n_columns};
      const hsize_t start[2] = {offset, 0};
      Handle        space(H5Screate_simple(ndims, dims, nullptr), H5Sclose);
      Handle        dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
      if (total > 0)
      {
        // Chunks of at most 64k values: large enough for fast I/O, small enough to compress. The
        // rows are split into equal chunks, since HDF5 allocates the last one whole.
        const hsize_t most     = std::max<hsize_t>(1, 65536 / n_columns);
        const hsize_t n_chunks = (total + most - 1) / most;
        const hsize_t chunk[2] = {(total + n_chunks - 1) / n_chunks, n_columns};
        H5Pset_chunk(dcpl, ndims, chunk);
        if (options.deflate > 0)
        {
          H5Pset_shuffle(dcpl);
          H5Pset_deflate(dcpl, options.deflate);
        }
      }
      Handle lcpl(intermediate_groups(), H5Pclose);
      Handle dataset(
          H5Dcreate2(file, name.c_str(), native_type<T>(), space, lcpl, dcpl, H5P_DEFAULT),
          H5Dclose);
      if (!on_every_rank(dataset.valid()))
        fail("cannot create dataset", name);
      Handle file_space(H5Dget_space(dataset), H5Sclose);
      Handle memory_space(H5Screate_simple(ndims, local, nullptr), H5Sclose);
      select_rows(file_space, memory_space, n_rows, start, local);
      Handle  dxpl(collective_transfer(), H5Pclose);
      const T dummy{};
      // An empty dataset (total is the same on every rank) has nothing to write.
      const bool written = total == 0 || H5Dwrite(dataset,
                                                  native_type<T>(),
                                                  memory_space,
                                                  file_space,
                                                  dxpl,
                                                  n_rows > 0 ? values : &dummy) >= 0;
      if (!on_every_rank(written))
        fail("cannot write dataset", name);
      bool ok = false;
      write_numeric_attribute(file, name, "rows_per_rank", rows.data(), rows.size(), false, ok);
      if (!on_every_rank(ok))
        fail("cannot write attribute 'rows_per_rank' of", name);
    }


    std::vector<std::uint64_t>
    File::rows_per_rank(const std::string &name)
    {
      if (!exists(name))
        fail("has no dataset", name);
      Handle attribute(
          H5Aopen_by_name(file, name.c_str(), "rows_per_rank", H5P_DEFAULT, H5P_DEFAULT),
          H5Aclose);
      if (!attribute.valid())
        fail("has no attribute 'rows_per_rank' on", name);
      Handle         space(H5Aget_space(attribute), H5Sclose);
      const hssize_t n = H5Sget_simple_extent_npoints(space);
      if (n != static_cast<hssize_t>(n_ranks))
        fail("was written by " + std::to_string(n) + " MPI ranks, this run has " +
                 std::to_string(n_ranks) + ": dataset",
             name);
      std::vector<std::uint64_t> rows(n_ranks);
      if (H5Aread(attribute, H5T_NATIVE_UINT64, rows.data()) < 0)
        fail("cannot read attribute 'rows_per_rank' of", name);
      return rows;
    }


    std::size_t
    File::rows(const std::string &name)
    {
      return rows_per_rank(name)[rank];
    }


    template <typename T>
    void
    File::read_column(const std::string &name,
                      T                 *values,
                      const std::size_t  n_rows,
                      const unsigned int n_columns)
    {
      const auto    rows  = rows_per_rank(name);
      std::uint64_t total = 0, offset = 0;
      for (unsigned int r = 0; r < n_ranks; ++r)
      {
        if (r == rank)
          offset = total;
        total += rows[r];
      }
      if (!on_every_rank(rows[rank] == n_rows))
        fail("holds " + std::to_string(rows[rank]) + " rows of rank " + std::to_string(rank) +
                 ", " + std::to_string(n_rows) + " were expected, in dataset",
             name);
      Handle dataset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
      if (!on_every_rank(dataset.valid()))
        fail("cannot open dataset", name);
      Handle    file_space(H5Dget_space(dataset), H5Sclose);
      const int ndims   = n_columns == 1 ? 1 : 2;
      hsize_t   dims[2] = {0, 0};
      if (H5Sget_simple_extent_ndims(file_space) != ndims)
        fail("has another shape than expected: dataset", name);
      H5Sget_simple_extent_dims(file_space, dims, nullptr);
      if (dims[0] != total || (ndims == 2 && dims[1] != n_columns))
        fail("has another shape than expected: dataset", name);
      // The stored type must be the one written: no silent conversion of a foreign file.
      Handle type(H5Dget_type(dataset), H5Tclose);
      if (H5Tget_class(type) != H5Tget_class(native_type<T>()) || H5Tget_size(type) != sizeof(T) ||
          (H5Tget_class(type) == H5T_INTEGER && H5Tget_sign(type) != H5Tget_sign(native_type<T>())))
        fail("has another type than expected: dataset", name);
      const hsize_t local[2] = {n_rows, n_columns};
      const hsize_t start[2] = {offset, 0};
      Handle        memory_space(H5Screate_simple(ndims, local, nullptr), H5Sclose);
      select_rows(file_space, memory_space, n_rows, start, local);
      Handle     dxpl(collective_transfer(), H5Pclose);
      T          dummy{};
      const bool read = total == 0 || H5Dread(dataset,
                                              native_type<T>(),
                                              memory_space,
                                              file_space,
                                              dxpl,
                                              n_rows > 0 ? values : &dummy) >= 0;
      if (!on_every_rank(read))
        fail("cannot read dataset", name);
    }


    void
    File::write_table(const std::string &path,
                      const std::string &column_names,
                      const unsigned int n_columns,
                      const double      *values,
                      const std::size_t  n_rows)
    {
      const hsize_t dims[2] = {n_rows, n_columns};
      Handle        space(H5Screate_simple(2, dims, nullptr), H5Sclose);
      Handle        dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
      if (n_rows > 0)
      {
        const hsize_t chunk[2] = {std::clamp<hsize_t>(4096 / n_columns, 1, n_rows), n_columns};
        H5Pset_chunk(dcpl, 2, chunk);
        if (options.deflate > 0)
        {
          H5Pset_shuffle(dcpl);
          H5Pset_deflate(dcpl, options.deflate);
        }
      }
      Handle lcpl(intermediate_groups(), H5Pclose);
      Handle dataset(
          H5Dcreate2(file, path.c_str(), H5T_NATIVE_DOUBLE, space, lcpl, dcpl, H5P_DEFAULT),
          H5Dclose);
      if (!on_every_rank(dataset.valid()))
        fail("cannot create dataset", path);
      if (n_rows > 0)
      {
        Handle file_space(H5Dget_space(dataset), H5Sclose);
        Handle memory_space(H5Screate_simple(2, dims, nullptr), H5Sclose);
        // Rank 0's rows: the others select nothing.
        if (rank != 0)
        {
          H5Sselect_none(file_space);
          H5Sselect_none(memory_space);
        }
        Handle dxpl(collective_transfer(), H5Pclose);
        if (!on_every_rank(
                H5Dwrite(dataset, H5T_NATIVE_DOUBLE, memory_space, file_space, dxpl, values) >= 0))
          fail("cannot write dataset", path);
      }
      set_attribute(path, "columns", column_names);
    }


    void
    File::write(const std::string &name, const double *v, const std::size_t n, const unsigned int c)
    {
      write_column(name, v, n, c);
    }
    void
    File::write(const std::string   &name,
                const std::uint64_t *v,
                const std::size_t    n,
                const unsigned int   c)
    {
      write_column(name, v, n, c);
    }
    void
    File::write(const std::string   &name,
                const std::uint32_t *v,
                const std::size_t    n,
                const unsigned int   c)
    {
      write_column(name, v, n, c);
    }
    void
    File::write(const std::string  &name,
                const std::int32_t *v,
                const std::size_t   n,
                const unsigned int  c)
    {
      write_column(name, v, n, c);
    }
    void
    File::write(const std::string &name, const char *v, const std::size_t n, const unsigned int c)
    {
      write_column(name, v, n, c);
    }
    void
    File::unit(const std::string &name, const std::string &unit)
    {
      set_attribute(name, "unit", unit);
    }

    void
    File::read(const std::string &name, double *v, const std::size_t n, const unsigned int c)
    {
      read_column(name, v, n, c);
    }
    void
    File::read(const std::string &name, std::uint64_t *v, const std::size_t n, const unsigned int c)
    {
      read_column(name, v, n, c);
    }
    void
    File::read(const std::string &name, std::uint32_t *v, const std::size_t n, const unsigned int c)
    {
      read_column(name, v, n, c);
    }
    void
    File::read(const std::string &name, std::int32_t *v, const std::size_t n, const unsigned int c)
    {
      read_column(name, v, n, c);
    }
    void
    File::read(const std::string &name, char *v, const std::size_t n, const unsigned int c)
    {
      read_column(name, v, n, c);
    }
  } // namespace hdf5
} // namespace frost
