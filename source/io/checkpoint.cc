#include <frost/base/input_error.h>
#include <frost/dem/state_file.h>
#include <frost/io/checkpoint.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace frost
{
  void
  CheckpointParameters::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoint");
    prm.declare_entry(
        "Interval",
        "0",
        dealii::Patterns::Integer(0),
        "Write a checkpoint of the whole state (mesh signature, material points, "
        "RVEs, time, probe history, output counters) to OUTPUT/checkpoint every this "
        "many steps; 0: only when the run receives SIGINT or SIGTERM, and when an RVE "
        "fails. Writing is atomic.");
    prm.declare_entry("Format",
                      "hdf5",
                      dealii::Patterns::Selection("hdf5|binary"),
                      "How the checkpoint stores the state: hdf5 (OUTPUT/checkpoint/state.h5, one "
                      "file for all ranks with a chunked dataset per field, readable with h5dump "
                      "and h5py; doc/checkpoints.md) or binary (one file per rank in Frost's own "
                      "framing). A restart reads either, whatever this entry says.");
    prm.declare_entry("Compression level",
                      "0",
                      dealii::Patterns::Integer(0, 9),
                      "zlib level of the datasets of an HDF5 checkpoint: 0 stores them as they are "
                      "(fastest), 1 to 9 compress them (smaller, slower to write).");
    prm.declare_entry("Restart from",
                      "",
                      dealii::Patterns::Anything(),
                      "Directory of a checkpoint to continue from (for example "
                      "output/checkpoint); empty: start afresh. The scene's grid, points, "
                      "material, DEM RVE and time step must be those the checkpoint was written "
                      "with, and so must the number of MPI ranks.");
    prm.leave_subsection();
  }


  void
  CheckpointParameters::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoint");
    interval     = prm.get_integer("Interval");
    format       = prm.get("Format") == "hdf5" ? CheckpointFormat::hdf5 : CheckpointFormat::binary;
    compression  = prm.get_integer("Compression level");
    restart_from = prm.get("Restart from");
    prm.leave_subsection();
  }


  namespace checkpoint
  {
    namespace
    {
      namespace fs = std::filesystem;

      constexpr char magic[8] = {'F', 'R', 'O', 'S', 'T', 'C', 'K', 'P'};

      using dem::fnv1a;

      /// Why the last system call failed, in words.
      std::string
      system_error()
      {
        return std::strerror(errno);
      }

      void
      sync_file(const fs::path &file)
      {
        const int fd = ::open(file.c_str(), O_RDONLY);
        if (fd >= 0)
        {
          ::fsync(fd);
          ::close(fd);
        }
      }

      /// Writes @p pieces to @p file and syncs it, with POSIX calls so that a failure (a full
      /// disk: ENOSPC at write or at fsync) is seen and named.
      void
      write_and_sync(const fs::path &file, const std::vector<std::string_view> &pieces)
      {
        const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0)
          throw std::runtime_error("cannot create '" + file.string() + "': " + system_error());
        for (const auto &p : pieces)
        {
          const char *data = p.data();
          std::size_t left = p.size();
          while (left > 0)
          {
            const ssize_t n = ::write(fd, data, left);
            if (n < 0 && errno == EINTR)
              continue;
            if (n <= 0)
            {
              const std::string why = system_error();
              ::close(fd);
              throw std::runtime_error("cannot write '" + file.string() + "': " + why);
            }
            data += n;
            left -= static_cast<std::size_t>(n);
          }
        }
        if (::fsync(fd) != 0 || ::close(fd) != 0)
          throw std::runtime_error("cannot write '" + file.string() + "': " + system_error());
      }

      /// Writes one file, magic | version | n_ranks | rank | step | payload length | payload |
      /// checksum, with the payload given in @p pieces, and syncs it to disk.
      void
      write_framed(const fs::path                      &file,
                   const std::vector<std::string_view> &pieces,
                   const std::uint32_t                  n_ranks,
                   const std::uint32_t                  rank,
                   const std::uint64_t                  step)
      {
        std::string head(magic, sizeof(magic));
        auto        put = [&](const auto v)
        { head.append(reinterpret_cast<const char *>(&v), sizeof(v)); };
        std::uint64_t length = 0;
        for (const auto &p : pieces)
          length += p.size();
        put(format_version);
        put(n_ranks);
        put(rank);
        put(step);
        put(length);
        std::uint64_t checksum = fnv1a(head.data(), head.size());
        for (const auto &p : pieces)
          checksum = fnv1a(p.data(), p.size(), checksum);
        std::vector<std::string_view> all;
        all.reserve(pieces.size() + 2);
        all.emplace_back(head);
        all.insert(all.end(), pieces.begin(), pieces.end());
        all.emplace_back(reinterpret_cast<const char *>(&checksum), sizeof(checksum));
        write_and_sync(file, all);
      }

      /// Puts the complete checkpoint @p tmp in the place of @p final_dir. Where the file system
      /// can, the two are exchanged in one atomic step (renameat2 with RENAME_EXCHANGE), so that
      /// a kill at any moment leaves a complete checkpoint under @p final_dir; elsewhere the old
      /// one is first moved to @p old, and read() recovers from a kill between the two renames.
      void
      swap_into_place(const fs::path &tmp, const fs::path &final_dir, const fs::path &old)
      {
        std::error_code ec;
        fs::remove_all(old, ec);
        if (fs::exists(final_dir))
        {
#ifdef RENAME_EXCHANGE
          if (::renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, final_dir.c_str(), RENAME_EXCHANGE) == 0)
          {
            fs::remove_all(tmp, ec);
            return;
          }
#endif
          fs::rename(final_dir, old);
        }
        fs::rename(tmp, final_dir);
        fs::remove_all(old, ec);
      }

      struct Frame
      {
        std::uint32_t n_ranks = 0, rank = 0;
        std::uint64_t step = 0;
        std::string   payload;
      };

      /// Reads and verifies one file; returns an error message or "" with @p f filled.
      std::string
      read_frame(const fs::path &file, Frame &f)
      {
        std::error_code ec;
        if (!fs::is_regular_file(file, ec))
          return "file '" + file.string() + "' is missing or unreadable";
        std::ifstream in(file, std::ios::binary | std::ios::ate);
        if (!in)
          return "file '" + file.string() + "' is missing or unreadable";
        // One buffer of the file's size, which becomes the payload in place.
        const std::streamoff size = in.tellg();
        in.seekg(0);
        std::string bytes(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
        if (size < 0 || !in.read(bytes.data(), bytes.size()))
          return "file '" + file.string() + "' is unreadable";
        const std::size_t head = sizeof(magic) + 3 * 4 + 2 * 8;
        if (bytes.size() < sizeof(magic) || std::memcmp(bytes.data(), magic, sizeof(magic)) != 0)
          return "file '" + file.string() + "' is not a Frost checkpoint file (wrong signature)";
        if (bytes.size() < head + 8)
          return "file '" + file.string() + "' is truncated";
        std::size_t pos = sizeof(magic);
        auto        get = [&](auto &v)
        {
          std::memcpy(&v, bytes.data() + pos, sizeof(v));
          pos += sizeof(v);
        };
        std::uint32_t version;
        std::uint64_t length;
        get(version);
        if (version != format_version)
          return "file '" + file.string() + "' has checkpoint format version " +
                 std::to_string(version) + "; this Frost reads version " +
                 std::to_string(format_version);
        get(f.n_ranks);
        get(f.rank);
        get(f.step);
        get(length);
        if (length > bytes.size() - head - 8 || bytes.size() != head + length + 8)
          return "file '" + file.string() + "' is truncated or has trailing data";
        std::uint64_t stored;
        std::memcpy(&stored, bytes.data() + head + length, sizeof(stored));
        if (stored != fnv1a(bytes.data(), head + length))
          return "file '" + file.string() + "' is corrupted (checksum mismatch)";
        bytes.resize(head + length);
        bytes.erase(0, head);
        f.payload = std::move(bytes);
        return "";
      }

      std::string
      rank_file(const unsigned int rank)
      {
        char name[32];
        std::snprintf(name, sizeof(name), "rank-%04u.bin", rank);
        return name;
      }

      /// Frost's own files of a checkpoint directory (the others are listed in files.bin).
      bool
      is_own_file(const std::string &name)
      {
        return name == "header.bin" || name == "files.bin" ||
               (name.rfind("rank-", 0) == 0 && name.size() > 4 &&
                name.compare(name.size() - 4, 4, ".bin") == 0);
      }

      /// Size and FNV-1a checksum of a file, read in pieces; false if it cannot be read.
      bool
      file_checksum(const fs::path &file, std::uint64_t &size, std::uint64_t &checksum)
      {
        std::error_code ec;
        if (!fs::is_regular_file(file, ec))
          return false;
        std::ifstream in(file, std::ios::binary);
        if (!in)
          return false;
        std::vector<char> buffer(1 << 20);
        checksum = fnv1a(buffer.data(), 0);
        size     = 0;
        while (in)
        {
          in.read(buffer.data(), buffer.size());
          const std::streamsize n = in.gcount();
          if (n > 0)
          {
            checksum = fnv1a(buffer.data(), static_cast<std::size_t>(n), checksum);
            size += static_cast<std::uint64_t>(n);
          }
        }
        return !in.bad();
      }

      /// One entry of files.bin.
      struct ListedFile
      {
        std::string   name;
        std::uint64_t size = 0, checksum = 0;

        template <class Archive>
        void
        walk(Archive &a)
        {
          a(name);
          a(size);
          a(checksum);
        }
      };

      /// Verifies the files listed in @p listing (files.bin's payload) in @p dir; returns an error
      /// message or "" with @p names filled.
      std::string
      verify_listed_files(const fs::path           &dir,
                          const std::string        &listing,
                          std::vector<std::string> &names)
      {
        try
        {
          Reader        reader(listing);
          std::uint64_t n = 0;
          reader.record_count(n, 3 * sizeof(std::uint64_t));
          for (std::uint64_t k = 0; k < n; ++k)
          {
            ListedFile f;
            f.walk(reader);
            if (f.name.empty() || f.name.find('/') != std::string::npos || is_own_file(f.name))
              return "file '" + (dir / "files.bin").string() + "' is malformed";
            std::uint64_t  size = 0, checksum = 0;
            const fs::path file = dir / f.name;
            if (!file_checksum(file, size, checksum))
              return "file '" + file.string() + "' is missing or unreadable";
            if (size != f.size)
              return "file '" + file.string() + "' is truncated or has trailing data (" +
                     std::to_string(size) + " bytes, " + std::to_string(f.size) + " when written)";
            if (checksum != f.checksum)
              return "file '" + file.string() + "' is corrupted (checksum mismatch)";
            names.push_back(f.name);
          }
          if (reader.position() != listing.size())
            return "file '" + (dir / "files.bin").string() + "' is malformed";
        }
        catch (const InputError &)
        {
          return "file '" + (dir / "files.bin").string() + "' is malformed";
        }
        return "";
      }
    } // namespace


    void
    write(const std::string                              &directory,
          MPI_Comm                                        comm,
          const std::uint64_t                             step,
          const std::string                              &header,
          const std::vector<std::string_view>            &part_pieces,
          const std::function<void(const std::string &)> &write_files)
    {
      const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(comm);
      const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
      const fs::path     final_dir(directory), tmp(directory + ".tmp"), old(directory + ".old");
      std::string        error;
      if (rank == 0)
      {
        std::error_code ec;
        fs::remove_all(tmp, ec);
        if (!fs::create_directories(tmp, ec) || ec)
          error = "cannot create '" + tmp.string() + "': " + ec.message();
      }
      error = dealii::Utilities::MPI::broadcast(comm, error, 0);
      if (!error.empty())
        throw WriteError("writing the checkpoint of step " + std::to_string(step) +
                         " failed: " + error + "; the previous checkpoint, if any, is kept in '" +
                         directory + "'");
      int ok = 1;
      try
      {
        if (!part_pieces.empty())
          write_framed(tmp / rank_file(rank), part_pieces, n_ranks, rank, step);
      }
      catch (const std::exception &e)
      {
        error = e.what();
        ok    = 0;
      }
      ok = dealii::Utilities::MPI::min(ok, comm);
      if (ok && write_files)
      {
        try
        {
          write_files(tmp.string());
        }
        catch (const std::exception &e)
        {
          error = e.what();
          ok    = 0;
        }
        ok = dealii::Utilities::MPI::min(ok, comm);
        if (ok && rank == 0)
        {
          // The further files, synced and listed in the order of their names.
          std::vector<std::string> names;
          for (const auto &entry : fs::directory_iterator(tmp))
            if (!is_own_file(entry.path().filename().string()))
              names.push_back(entry.path().filename().string());
          std::sort(names.begin(), names.end());
          Writer        listing;
          std::uint64_t n = names.size();
          listing.record_count(n, 0);
          for (const auto &name : names)
          {
            ListedFile f;
            f.name = name;
            sync_file(tmp / name);
            if (!file_checksum(tmp / name, f.size, f.checksum))
            {
              error = "cannot read back '" + (tmp / name).string() + "'";
              ok    = 0;
              break;
            }
            f.walk(listing);
          }
          if (ok)
            write_framed(tmp / "files.bin", {listing.bytes}, n_ranks, 0, step);
        }
      }
      // The header last, once every part is on disk: a directory with a header is complete.
      ok = dealii::Utilities::MPI::min(ok, comm);
      if (ok && rank == 0)
      {
        try
        {
          write_framed(tmp / "header.bin", {header}, n_ranks, 0, step);
          swap_into_place(tmp, final_dir, old);
        }
        catch (const std::exception &e)
        {
          error = e.what();
          ok    = 0;
        }
      }
      ok = dealii::Utilities::MPI::min(ok, comm);
      if (!ok)
      {
        // What the failed write left behind goes, so that a full disk gets its space back.
        if (rank == 0)
        {
          std::error_code ec;
          fs::remove_all(tmp, ec);
        }
        error = first_message(error, comm);
        throw WriteError("writing the checkpoint of step " + std::to_string(step) + " to '" +
                         directory + "' failed" + (error.empty() ? std::string() : ": " + error) +
                         "; the previous checkpoint, if any, is kept in '" + directory + "'");
      }
    }


    Contents
    read(const std::string &directory, MPI_Comm comm)
    {
      const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(comm);
      const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
      fs::path           dir(directory);
      Frame              header, part;
      std::string        error;
      // A kill between swap_into_place()'s renames: the new checkpoint is complete in .tmp (its
      // header is written last), the previous one in .old.
      if (!fs::exists(dir / "header.bin"))
      {
        if (fs::exists(fs::path(directory + ".tmp") / "header.bin"))
          dir = directory + ".tmp";
        else if (fs::exists(fs::path(directory + ".old") / "header.bin"))
          dir = directory + ".old";
      }
      if (!fs::is_directory(dir))
        error = "it is not a directory";
      if (error.empty())
        error = read_frame(dir / "header.bin", header);
      if (error.empty() && header.n_ranks != n_ranks)
        error = "it was written by " + std::to_string(header.n_ranks) +
                " MPI ranks and this run has " + std::to_string(n_ranks) +
                "; restart with the same number of ranks";
      // Rank 0 verifies the further files (every rank reads them afterwards, through deal.II or
      // HDF5): if they hold the ranks' state (state.h5), there are no rank files.
      std::vector<std::string> files;
      // Without files.bin, the files it would list cannot be verified: an HDF5 state or a forest
      // beside no listing is a damaged checkpoint, not a binary one.
      if (error.empty() && rank == 0 && !fs::exists(dir / "files.bin") &&
          (fs::exists(dir / "state.h5") || fs::exists(dir / "forest")))
        error = "file '" + (dir / "files.bin").string() +
                "' is missing: the checkpoint's state.h5 and forest files cannot be verified";
      if (error.empty() && rank == 0 && fs::exists(dir / "files.bin"))
      {
        Frame listing;
        error = read_frame(dir / "files.bin", listing);
        if (error.empty() && (listing.step != header.step || listing.n_ranks != header.n_ranks))
          error = "file '" + (dir / "files.bin").string() +
                  "' belongs to another checkpoint (step " + std::to_string(listing.step) +
                  ", the header's is " + std::to_string(header.step) + ")";
        if (error.empty())
          error = verify_listed_files(dir, listing.payload, files);
      }
      int in_hdf5 = std::find(files.begin(), files.end(), "state.h5") != files.end();
      if (n_ranks > 1)
        in_hdf5 = dealii::Utilities::MPI::max(in_hdf5, comm);
      if (error.empty() && !in_hdf5)
        error = read_frame(dir / rank_file(rank), part);
      if (error.empty() && !in_hdf5 &&
          (part.rank != rank || part.step != header.step || part.n_ranks != header.n_ranks))
        error = "file '" + (dir / rank_file(rank)).string() +
                "' belongs to another checkpoint (step " + std::to_string(part.step) +
                ", the header's is " + std::to_string(header.step) + ")";
      // The first error of any rank stops all of them with one message.
      const auto errors = dealii::Utilities::MPI::all_gather(comm, error);
      for (const auto &e : errors)
        if (!e.empty())
          throw InputError("Checkpoint/Restart from = '" + directory + "' cannot be used: " + e +
                           ".");
      files = dealii::Utilities::MPI::broadcast(comm, files, 0);
      return {header.step,
              std::move(header.payload),
              std::move(part.payload),
              std::move(files),
              dir.string()};
    }
  } // namespace checkpoint
} // namespace frost
