#include <frost/base/input_error.h>
#include <frost/io/hdf5_output.h>
#include <frost/io/output_parameters.h>
#include <frost/io/output_patches.h>
#include <frost/io/vtu_output.h>

#include <deal.II/base/utilities.h>
#include <deal.II/numerics/data_out.h>

#include <fstream>
#include <sstream>

namespace frost
{
  template <int dim>
  VtuOutput<dim>::VtuOutput(const std::string &directory)
      : directory(directory)
  {
  }


  template <int dim>
  template <class DataOutType>
  std::string
  VtuOutput<dim>::write_pieces(DataOutType &data_out, const std::string &base, MPI_Comm comm) const
  {
    const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const std::string  stem    = base + "-" + dealii::Utilities::int_to_string(counter, 5);
    auto               piece   = [&](unsigned int r)
    { return stem + "." + dealii::Utilities::int_to_string(r, 4) + ".vtu"; };
    std::string error;
    {
      std::ofstream out(directory + "/" + piece(rank));
      data_out.write_vtu(out);
      error = write_failure(out, directory + "/" + piece(rank));
    }
    if (rank == 0 && error.empty())
    {
      std::vector<std::string> pieces;
      for (unsigned int r = 0; r < n_ranks; ++r)
        pieces.push_back(piece(r));
      std::ofstream out(directory + "/" + stem + ".pvtu");
      data_out.write_pvtu_record(out, pieces);
      error = write_failure(out, directory + "/" + stem + ".pvtu");
    }
    throw_write_error_on_every_rank(error, comm);
    return stem + ".pvtu";
  }


  template <int dim>
  void
  VtuOutput<dim>::write(const mpm::BackgroundGrid<dim> &grid,
                        const mpm::MaterialPoints<dim> &points,
                        const NodalFields              &nodal_fields,
                        const double                    time)
  {
    const MPI_Comm comm = grid.comm;

    {
      dealii::DataOut<dim> data_out;
      build_grid_patches(data_out, grid, nodal_fields);
      solution_records.emplace_back(time, write_pieces(data_out, "solution", comm));
    }

    {
      PointPatches<dim> data_out;
      data_out.build_patches(points.particle_handler);
      particle_records.emplace_back(time, write_pieces(data_out, "particles", comm));
    }

    std::string error;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      std::ofstream s(directory + "/solution.pvd");
      dealii::DataOutBase::write_pvd_record(s, solution_records);
      error = write_failure(s, directory + "/solution.pvd");
      std::ofstream p(directory + "/particles.pvd");
      dealii::DataOutBase::write_pvd_record(p, particle_records);
      if (error.empty())
        error = write_failure(p, directory + "/particles.pvd");
    }
    // Rank 0 alone writes the records; every rank stops.
    throw_write_error_on_every_rank(error, comm);
    ++counter;
  }

  template <int dim>
  std::string
  VtuOutput<dim>::serialize() const
  {
    std::ostringstream out;
    out.precision(17);
    out << counter << '\n';
    for (const auto *records : {&solution_records, &particle_records})
    {
      out << records->size() << '\n';
      for (const auto &[time, name] : *records)
        out << time << ' ' << name << '\n';
    }
    return out.str();
  }


  template <int dim>
  void
  VtuOutput<dim>::deserialize(const std::string &bytes)
  {
    if (bytes.rfind("hdf5\n", 0) == 0)
      throw InputError("Checkpoint/Restart from: the checkpoint's run wrote its fields with "
                       "'Output/Format = hdf5'; continue it with the same format.");
    std::istringstream in(bytes);
    in >> counter;
    for (auto *records : {&solution_records, &particle_records})
    {
      std::size_t n = 0;
      in >> n;
      records->resize(n);
      for (auto &[time, name] : *records)
        in >> time >> name;
    }
    if (!in)
      throw InputError("The checkpoint's output records cannot be read.");
  }


  template <int dim>
  std::unique_ptr<FieldOutput<dim>>
  make_field_output(const OutputParameters &parameters)
  {
    if (parameters.format == OutputFormat::hdf5)
      return std::make_unique<Hdf5Output<dim>>(parameters.directory);
    return std::make_unique<VtuOutput<dim>>(parameters.directory);
  }


  template class VtuOutput<2>;
  template std::unique_ptr<FieldOutput<2>>
  make_field_output<2>(const OutputParameters &);
} // namespace frost
