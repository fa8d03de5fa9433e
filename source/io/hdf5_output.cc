#include <frost/base/input_error.h>
#include <frost/io/hdf5_output.h>
#include <frost/io/output_patches.h>

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/utilities.h>
#include <deal.II/grid/reference_cell.h>
#include <deal.II/numerics/data_out.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace frost
{
  namespace
  {
    /// Writes @p entries as one temporal collection to @p file, through a temporary file that
    /// replaces it; returns a failure message or "".
    std::string
    write_xdmf(const std::string &file, const std::vector<std::string> &entries)
    {
      const std::string tmp = file + ".tmp";
      {
        std::ofstream out(tmp);
        out << "<?xml version=\"1.0\" ?>\n"
            << "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
            << "<Xdmf Version=\"2.0\">\n"
            << "  <Domain>\n"
            << "    <Grid Name=\"CellTime\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
        for (const auto &e : entries)
          out << e;
        out << "    </Grid>\n"
            << "  </Domain>\n"
            << "</Xdmf>\n";
        out.flush();
        const std::string error = write_failure(out, tmp);
        if (!error.empty())
          return error;
      }
      if (std::rename(tmp.c_str(), file.c_str()) != 0)
        return "cannot move '" + tmp + "' to '" + file + "'";
      return "";
    }


    /// Writes @p data_out's patches to DIRECTORY/NAME (collective) and returns the XDMF entry of
    /// the output at @p time; a failure on any rank throws WriteError on every rank.
    template <class DataOutType>
    std::string
    write_h5(const DataOutType           &data_out,
             const std::string           &directory,
             const std::string           &name,
             const double                 time,
             const dealii::ReferenceCell &cell,
             const MPI_Comm               comm)
    {
      // Shared vertices once (the grid's Q1 patches), and the layout the XDMF reader expects.
      dealii::DataOutBase::DataOutFilter filter(
          dealii::DataOutBase::DataOutFilterFlags(true, true));
      std::string error, entry;
      try
      {
        data_out.write_filtered_data(filter);
        data_out.write_hdf5_parallel(filter, directory + "/" + name, comm);
        entry = data_out.create_xdmf_entry(filter, name, time, comm).get_xdmf_content(3, cell);
      }
      catch (const std::exception &e)
      {
        error = "cannot write '" + directory + "/" + name + "': " + e.what();
      }
      throw_write_error_on_every_rank(error, comm);
      return entry;
    }
  } // namespace


  template <int dim>
  Hdf5Output<dim>::Hdf5Output(const std::string &directory)
      : directory(directory)
  {
  }


  template <int dim>
  void
  Hdf5Output<dim>::write(const mpm::BackgroundGrid<dim> &grid,
                         const mpm::MaterialPoints<dim> &points,
                         const NodalFields              &nodal_fields,
                         const double                    time)
  {
    const MPI_Comm    comm  = grid.comm;
    const std::string index = dealii::Utilities::int_to_string(counter, 5);
    {
      dealii::DataOut<dim> data_out;
      build_grid_patches(data_out, grid, nodal_fields);
      solution_entries.push_back(write_h5(data_out,
                                          directory,
                                          "solution-" + index + ".h5",
                                          time,
                                          dealii::ReferenceCells::get_hypercube<dim>(),
                                          comm));
    }
    {
      PointPatches<dim> data_out;
      data_out.build_patches(points.particle_handler);
      particle_entries.push_back(write_h5(data_out,
                                          directory,
                                          "particles-" + index + ".h5",
                                          time,
                                          dealii::ReferenceCells::Vertex,
                                          comm));
    }
    std::string error;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      error = write_xdmf(directory + "/solution.xdmf", solution_entries);
      if (error.empty())
        error = write_xdmf(directory + "/particles.xdmf", particle_entries);
    }
    // Rank 0 alone writes the indices; every rank stops.
    throw_write_error_on_every_rank(error, comm);
    ++counter;
  }


  template <int dim>
  std::string
  Hdf5Output<dim>::serialize() const
  {
    std::ostringstream out;
    out << "hdf5\n" << counter << '\n';
    for (const auto *entries : {&solution_entries, &particle_entries})
    {
      out << entries->size() << '\n';
      for (const auto &e : *entries)
        out << e.size() << '\n' << e;
    }
    return out.str();
  }


  template <int dim>
  void
  Hdf5Output<dim>::deserialize(const std::string &bytes)
  {
    if (bytes.rfind("hdf5\n", 0) != 0)
      throw InputError("Checkpoint/Restart from: the checkpoint's run wrote its fields with "
                       "'Output/Format = vtu'; continue it with the same format.");
    std::istringstream in(bytes.substr(5));
    in >> counter;
    for (auto *entries : {&solution_entries, &particle_entries})
    {
      std::size_t n = 0;
      in >> n;
      if (!in || n > bytes.size())
        break;
      entries->resize(n);
      for (auto &e : *entries)
      {
        std::size_t size = 0;
        in >> size;
        in.get();
        if (!in || size > bytes.size())
          break;
        e.resize(size);
        in.read(e.data(), size);
      }
    }
    if (!in)
      throw InputError("The checkpoint's output records cannot be read.");
  }


  template class Hdf5Output<2>;
} // namespace frost
