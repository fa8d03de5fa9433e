#include <frost/base/input_error.h>
#include <frost/io/hdf5_file.h>
#include <frost/io/records_file.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

namespace frost
{
  namespace
  {
    namespace fs = std::filesystem;

    /// A CSV file of numbers: its header and its rows.
    struct Table
    {
      std::vector<std::string> columns;
      std::vector<double>      values; // row by row
    };

    Table
    read_csv(const fs::path &file)
    {
      Table         t;
      std::ifstream in(file);
      std::string   line;
      if (!std::getline(in, line))
        return t;
      t.columns = dealii::Utilities::split_string_list(line, ',');
      while (std::getline(in, line))
      {
        if (line.empty())
          continue;
        const auto cells = dealii::Utilities::split_string_list(line, ',');
        // A row cut short by a kill while it was appended is left out.
        if (cells.size() != t.columns.size())
          continue;
        for (const auto &c : cells)
        {
          char        *end   = nullptr;
          const double value = std::strtod(c.c_str(), &end);
          t.values.push_back(end != c.c_str() ? value : std::numeric_limits<double>::quiet_NaN());
        }
      }
      return t;
    }

    /// The unit of a record's column, by its name (SI; doc/output.md).
    std::string
    unit_of(const std::string &column)
    {
      static const std::map<std::string, std::string> units = {{"time", "s"},
                                                               {"x", "m"},
                                                               {"y", "m"},
                                                               {"ux", "m"},
                                                               {"uy", "m"},
                                                               {"T", "C"},
                                                               {"p", "Pa"},
                                                               {"Sl", "1"},
                                                               {"eps_v", "1"},
                                                               {"eps_d", "1"},
                                                               {"sigma_v", "Pa"},
                                                               {"sigma_d", "Pa"},
                                                               {"sxx", "Pa"},
                                                               {"syy", "Pa"},
                                                               {"sxy", "Pa"},
                                                               {"phi", "1"},
                                                               {"V", "m^3/m"},
                                                               {"rve", "1"},
                                                               {"id", "1"},
                                                               {"r0", "m"},
                                                               {"r", "m"},
                                                               {"i", "1"},
                                                               {"j", "1"},
                                                               {"xi", "m"},
                                                               {"yi", "m"},
                                                               {"xj", "m"},
                                                               {"yj", "m"},
                                                               {"fn", "N"},
                                                               {"ft", "N"},
                                                               {"bonded", "1"},
                                                               {"ax", "m"},
                                                               {"ay", "m"},
                                                               {"bx", "m"},
                                                               {"by", "m"},
                                                               {"rves", "1"},
                                                               {"failed", "1"},
                                                               {"intact_bonds", "1"},
                                                               {"bonds_formed", "1"},
                                                               {"broken_tension", "1"},
                                                               {"broken_shear", "1"},
                                                               {"melted", "1"},
                                                               {"mean_coordination", "1"},
                                                               {"max_unbalanced_force", "1"}};
      const auto                                      it    = units.find(column);
      return it == units.end() ? "" : it->second;
    }

    std::string
    joined(const std::vector<std::string> &parts)
    {
      std::string s;
      for (const auto &p : parts)
        s += (s.empty() ? "" : ",") + p;
      return s;
    }

    void
    add_table(hdf5::File &file, const std::string &path, const Table &t)
    {
      const unsigned int n = std::max<std::size_t>(1, t.columns.size());
      file.write_table(path, joined(t.columns), n, t.values.data(), t.values.size() / n);
      std::vector<std::string> units;
      for (const auto &c : t.columns)
        units.push_back(unit_of(c));
      file.set_attribute(path, "units", joined(units));
    }
  } // namespace


  void
  write_records_file(const std::string &directory,
                     const std::string &parameters,
                     const std::string &model_record)
  {
    const fs::path dir(directory), tmp = dir / "records.h5.tmp", final_file = dir / "records.h5";
    try
    {
      hdf5::File file(tmp.string(), hdf5::File::Mode::create, MPI_COMM_SELF);
      file.set_attribute("", "format", std::string("Frost records"));
      file.set_attribute("", "parameters", parameters);
      // The probes: probes.csv's columns NAME:FIELD, one dataset per NAME.
      if (fs::exists(dir / "probes.csv"))
      {
        const Table                                  all = read_csv(dir / "probes.csv");
        std::vector<std::string>                     names;
        std::map<std::string, std::vector<unsigned>> columns_of;
        for (unsigned int c = 1; c < all.columns.size(); ++c)
        {
          const auto colon = all.columns[c].find(':');
          const auto name  = all.columns[c].substr(0, colon);
          if (columns_of.find(name) == columns_of.end())
            names.push_back(name);
          columns_of[name].push_back(c);
        }
        const std::size_t n_rows = all.columns.empty() ? 0 : all.values.size() / all.columns.size();
        for (const auto &name : names)
        {
          Table t;
          t.columns.push_back("time");
          for (const unsigned c : columns_of[name])
            t.columns.push_back(all.columns[c].substr(all.columns[c].find(':') + 1));
          for (std::size_t r = 0; r < n_rows; ++r)
          {
            t.values.push_back(all.values[r * all.columns.size()]);
            for (const unsigned c : columns_of[name])
              t.values.push_back(all.values[r * all.columns.size() + c]);
          }
          add_table(file, "probes/" + name, t);
        }
      }
      // The model's record (one row per probe record).
      if (!model_record.empty() && fs::exists(dir / model_record))
        add_table(file, fs::path(model_record).stem().string(), read_csv(dir / model_record));
      // The snapshots, in the order of their names.
      std::vector<std::string> files;
      for (const auto &entry : fs::directory_iterator(dir))
        files.push_back(entry.path().filename().string());
      std::sort(files.begin(), files.end());
      const std::regex particles("particles_t=(.*)\\.csv");
      const std::regex rve("rve_(.*)_t=(.*)_(grains|contacts|cell)\\.csv");
      std::smatch      m;
      for (const auto &f : files)
      {
        if (std::regex_match(f, m, particles))
          add_table(file, "snapshots/t=" + m[1].str() + "/particles", read_csv(dir / f));
        else if (std::regex_match(f, m, rve))
          add_table(file,
                    "snapshots/t=" + m[2].str() + "/rve_" + m[1].str() + "/" + m[3].str(),
                    read_csv(dir / f));
      }
      file.close();
    }
    catch (const std::exception &e)
    {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw WriteError("cannot write '" + final_file.string() + "': " + e.what());
    }
    std::error_code ec;
    fs::rename(tmp, final_file, ec);
    if (ec)
      throw WriteError("cannot move '" + tmp.string() + "' to '" + final_file.string() +
                       "': " + ec.message());
  }
} // namespace frost
