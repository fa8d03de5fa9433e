#include <frost/base/input_error.h>
#include <frost/io/vtu_output.h>

#include <deal.II/base/utilities.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/particles/data_out.h>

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
  VtuOutput<dim>::write(
      const mpm::BackgroundGrid<dim>                                      &grid,
      const mpm::MaterialPoints<dim>                                      &points,
      const std::vector<std::pair<std::string, const mpm::NodalVector *>> &nodal_fields,
      const double                                                         time)
  {
    using Layout        = mpm::PropertyLayout<dim>;
    const MPI_Comm comm = grid.comm;

    {
      dealii::DataOut<dim> data_out;
      data_out.attach_dof_handler(grid.dof_handler);
      for (const auto &[name, vector] : nodal_fields)
        data_out.add_data_vector(*vector, name);
      dealii::Vector<float> subdomain(grid.triangulation.n_active_cells());
      subdomain = static_cast<float>(grid.triangulation.locally_owned_subdomain());
      data_out.add_data_vector(subdomain, "subdomain");
      data_out.build_patches(grid.mapping);
      solution_records.emplace_back(time, write_pieces(data_out, "solution", comm));
    }

    {
      std::vector<std::string> names(Layout::n_properties, "");
      std::vector<dealii::DataComponentInterpretation::DataComponentInterpretation> kinds(
          Layout::n_properties,
          dealii::DataComponentInterpretation::component_is_scalar);
      auto set_scalar = [&](unsigned int i, const std::string &n) { names[i] = n; };
      auto set_vector = [&](unsigned int i, const std::string &n)
      {
        for (unsigned int d = 0; d < dim; ++d)
        {
          names[i + d] = n;
          kinds[i + d] = dealii::DataComponentInterpretation::component_is_part_of_vector;
        }
      };
      set_scalar(Layout::material_id, "material_id");
      set_scalar(Layout::volume, "volume");
      set_scalar(Layout::initial_volume, "initial_volume");
      set_scalar(Layout::solid_mass, "solid_mass");
      set_scalar(Layout::liquid_mass, "liquid_mass");
      set_scalar(Layout::temperature, "T");
      set_scalar(Layout::pore_pressure, "p");
      set_scalar(Layout::liquid_saturation, "Sl");
      set_scalar(Layout::porosity, "porosity");
      set_vector(Layout::solid_velocity, "v_s");
      set_vector(Layout::liquid_velocity, "v_l");
      set_vector(Layout::displacement, "u");
      const char *sym2[] = {"sxx", "syy", "sxy"};
      const char *sym3[] = {"sxx", "syy", "szz", "sxy", "sxz", "syz"};
      for (unsigned int i = 0; i < Layout::n_sym; ++i)
        set_scalar(Layout::effective_stress + i, dim == 2 ? sym2[i] : sym3[i]);
      set_vector(Layout::domain_half_length, "gimp_half_length");
      set_vector(Layout::temperature_gradient, "grad_T");
      set_vector(Layout::pressure_gradient, "grad_p");
      const char *strain2[] = {"exx", "eyy", "exy"};
      const char *strain3[] = {"exx", "eyy", "ezz", "exy", "exz", "eyz"};
      for (unsigned int i = 0; i < Layout::n_sym; ++i)
        set_scalar(Layout::strain + i, dim == 2 ? strain2[i] : strain3[i]);
      // The stress model of the point: 1 where a DEM RVE gives its stress.
      set_scalar(Layout::rve, "rve");

      dealii::Particles::DataOut<dim> data_out;
      data_out.build_patches(points.particle_handler, names, kinds);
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


  template class VtuOutput<2>;
} // namespace frost
