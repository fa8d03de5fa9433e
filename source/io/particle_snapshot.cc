#include <frost/io/particle_snapshot.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

namespace frost
{
  template <int dim>
  std::string
  write_particle_snapshot(const mpm::MaterialPoints<dim> &points,
                          const std::string              &directory,
                          const double                    time,
                          const MPI_Comm                  comm)
  {
    using Layout                   = mpm::PropertyLayout<dim>;
    constexpr unsigned int columns = 2 * dim + 6 + Layout::n_sym;
    std::vector<double>    local;
    for (const auto &p : points.particle_handler)
    {
      const auto props = p.get_properties();
      local.push_back(static_cast<double>(p.get_id()));
      for (unsigned int d = 0; d < dim; ++d)
        local.push_back(p.get_location()[d]);
      for (unsigned int d = 0; d < dim; ++d)
        local.push_back(props[Layout::displacement + d]);
      local.push_back(props[Layout::temperature]);
      local.push_back(props[Layout::pore_pressure]);
      local.push_back(props[Layout::liquid_saturation]);
      for (unsigned int c = 0; c < Layout::n_sym; ++c)
        local.push_back(props[Layout::effective_stress + c]);
      local.push_back(props[Layout::porosity]);
      local.push_back(props[Layout::volume]);
      local.push_back(props[Layout::rve]);
    }
    char name[64];
    std::snprintf(name, sizeof(name), "particles_t=%g.csv", time);
    const std::string file = directory + "/" + name;
    const auto        all  = dealii::Utilities::MPI::gather(comm, local, 0);
    if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
      return file;
    std::vector<const double *> rows;
    for (const auto &block : all)
      for (std::size_t k = 0; k + columns + 1 <= block.size(); k += columns + 1)
        rows.push_back(&block[k]);
    std::sort(rows.begin(),
              rows.end(),
              [](const double *a, const double *b) { return a[0] < b[0]; });
    const std::string temporary = file + ".part";
    {
      std::ofstream out(temporary);
      out << (dim == 2 ? "x,y,ux,uy,T,p,Sl,sxx,syy,sxy,phi,V,rve\n"
                       : "x,y,z,ux,uy,uz,T,p,Sl,sxx,syy,szz,sxy,sxz,syz,phi,V,rve\n");
      char buffer[32];
      for (const double *row : rows)
      {
        for (unsigned int c = 1; c <= columns; ++c)
        {
          std::snprintf(buffer, sizeof(buffer), "%s%.12g", c > 1 ? "," : "", row[c]);
          out << buffer;
        }
        out << '\n';
      }
      AssertThrow(out.good(), dealii::ExcMessage("Could not write " + temporary));
    }
    std::filesystem::rename(temporary, file);
    return file;
  }

  template std::string
  write_particle_snapshot<2>(const mpm::MaterialPoints<2> &, const std::string &, double, MPI_Comm);
} // namespace frost
