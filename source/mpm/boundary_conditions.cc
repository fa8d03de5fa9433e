#include <frost/base/input_error.h>
#include <frost/mpm/boundary_conditions.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>

namespace frost
{
  namespace mpm
  {
    namespace
    {
      const char *const face_names[] = {"left", "right", "bottom", "top", "front", "back"};

      /// Splits at commas that are not inside parentheses (muparser functions take commas).
      std::vector<std::string>
      split_top_level(const std::string &text)
      {
        std::vector<std::string> parts(1);
        int                      depth = 0;
        for (const char c : text)
        {
          if (c == '(')
            ++depth;
          else if (c == ')')
            --depth;
          if (c == ',' && depth == 0)
            parts.emplace_back();
          else
            parts.back() += c;
        }
        for (auto &p : parts)
          p = dealii::Utilities::trim(p);
        return parts;
      }

      /// Splits 'REGION: REST' at the first colon outside parentheses.
      std::pair<std::string, std::string>
      split_region(const std::string &item, const std::string &entry, const std::string &form)
      {
        int depth = 0;
        for (std::size_t i = 0; i < item.size(); ++i)
        {
          if (item[i] == '(')
            ++depth;
          else if (item[i] == ')')
            --depth;
          else if (item[i] == ':' && depth == 0)
            return {dealii::Utilities::trim(item.substr(0, i)),
                    dealii::Utilities::trim(item.substr(i + 1))};
        }
        throw InputError("Entry '" + entry + "': '" + item + "' is not of the form '" + form +
                         "'.");
      }

      template <int dim>
      std::string
      allowed_regions(const bool allow_segment)
      {
        std::string s;
        for (unsigned int f = 0; f < 2 * dim; ++f)
          s += std::string(f ? ", " : "") + face_names[f] + " (" + std::to_string(f) + ")";
        if (allow_segment)
          s += std::string(dim == 2 ? ", segment(x0, y0, x1, y1)"
                                    : ", segment(x0, y0, z0, x1, y1, z1)") +
               ", where(EXPRESSION) (the nodes where a muparser expression of " +
               (dim == 2 ? "x, y" : "x, y, z") + " is positive)";
        return s;
      }
    } // namespace


    template <int dim>
    BoundaryRegion<dim>
    BoundaryRegion<dim>::parse(const std::string &text,
                               const std::string &entry,
                               const bool         allow_segment)
    {
      BoundaryRegion<dim> region;
      region.text             = dealii::Utilities::trim(text);
      const std::string &name = region.text;
      for (unsigned int f = 0; f < 2 * dim; ++f)
        if (name == face_names[f] || name == std::to_string(f))
        {
          region.boundary_id = f;
          return region;
        }
      if (allow_segment && name.rfind("where(", 0) == 0 && name.back() == ')')
      {
        region.selector =
            std::make_shared<const Expression<dim>>(name.substr(6, name.size() - 7), entry);
        return region;
      }
      if (allow_segment && name.rfind("segment(", 0) == 0 && name.back() == ')')
      {
        const auto coordinates = split_top_level(name.substr(8, name.size() - 9));
        bool       ok          = coordinates.size() == 2 * dim;
        for (unsigned int i = 0; ok && i < 2 * dim; ++i)
        {
          try
          {
            std::size_t  used                        = 0;
            const double v                           = std::stod(coordinates[i], &used);
            ok                                       = used == coordinates[i].size();
            (i < dim ? region.a : region.b)[i % dim] = v;
          }
          catch (const std::exception &)
          {
            ok = false;
          }
        }
        if (ok)
        {
          region.is_segment = true;
          return region;
        }
      }
      throw InputError("Entry '" + entry + "': unknown region '" + name +
                       "'. Allowed: " + allowed_regions<dim>(allow_segment) + ".");
    }


    template <int dim>
    bool
    BoundaryRegion<dim>::contains(const dealii::Point<dim>  &x,
                                  const BackgroundGrid<dim> &grid,
                                  const double               h_min) const
    {
      const double tolerance = 1e-9 * (grid.upper - grid.lower).norm();
      if (selector)
        return selector->value(x, 0.0) > 0.0;
      if (!is_segment)
      {
        const unsigned int d = boundary_id / 2;
        const double       w = boundary_id % 2 == 0 ? grid.lower[d] : grid.upper[d];
        return std::abs(x[d] - w) <= tolerance;
      }
      const dealii::Tensor<1, dim> ab = b - a;
      const double                 L2 = ab.norm_square();
      const double                 s  = L2 > 0 ? std::clamp(((x - a) * ab) / L2, 0.0, 1.0) : 0.0;
      return (x - (a + s * ab)).norm() <= 0.5 * h_min + tolerance;
    }


    template <int dim>
    std::vector<ScalarCondition<dim>>
    parse_scalar_conditions(const std::string &text,
                            const std::string &entry,
                            const bool         allow_segment)
    {
      std::vector<ScalarCondition<dim>> result;
      for (const std::string &item : dealii::Utilities::split_string_list(text, ';'))
      {
        if (item.empty())
          continue;
        const auto [where, what] = split_region(item, entry, "REGION: EXPRESSION");
        result.push_back({BoundaryRegion<dim>::parse(where, entry, allow_segment),
                          std::make_shared<Expression<dim>>(what, entry)});
      }
      return result;
    }


    template <int dim>
    std::vector<ComponentCondition<dim>>
    parse_component_conditions(const std::string &text, const std::string &entry)
    {
      const std::string                    form = "REGION: x = EXPRESSION, y = EXPRESSION";
      std::vector<ComponentCondition<dim>> result;
      for (const std::string &item : dealii::Utilities::split_string_list(text, ';'))
      {
        if (item.empty())
          continue;
        const auto [where, what] = split_region(item, entry, form);
        const auto region        = BoundaryRegion<dim>::parse(where, entry, true);
        for (const std::string &part : split_top_level(what))
        {
          const auto        eq = part.find('=');
          const std::string c =
              eq == std::string::npos ? "" : dealii::Utilities::trim(part.substr(0, eq));
          const int component = c == "x" ? 0 : c == "y" ? 1 : (c == "z" && dim == 3) ? 2 : -1;
          if (component < 0)
            throw InputError("Entry '" + entry + "': '" + part +
                             "' is not 'COMPONENT = EXPRESSION' with a component " +
                             (dim == 2 ? "x or y" : "x, y or z") + " (form: '" + form + "').");
          result.push_back({region,
                            static_cast<unsigned int>(component),
                            std::make_shared<Expression<dim>>(part.substr(eq + 1), entry)});
        }
      }
      return result;
    }


    template <int dim>
    std::vector<VectorCondition<dim>>
    parse_vector_conditions(const std::string &text, const std::string &entry)
    {
      std::vector<VectorCondition<dim>> result;
      for (const std::string &item : dealii::Utilities::split_string_list(text, ';'))
      {
        if (item.empty())
          continue;
        const auto [where, what] = split_region(item,
                                                entry,
                                                dim == 2 ? "REGION: EXPRESSION_x, EXPRESSION_y"
                                                         : "REGION: EXPRESSION_x, EXPRESSION_y, "
                                                           "EXPRESSION_z");
        VectorCondition<dim> c;
        c.region          = BoundaryRegion<dim>::parse(where, entry, false);
        const auto values = split_top_level(what);
        if (values.size() != dim)
          throw InputError("Entry '" + entry + "': '" + item + "' gives " +
                           std::to_string(values.size()) + " components; a vector on a face " +
                           "takes " + std::to_string(dim) + " expressions separated by commas.");
        for (const auto &v : values)
          c.value.push_back(std::make_shared<Expression<dim>>(v, entry));
        result.push_back(c);
      }
      return result;
    }


    template <int dim>
    double
    smallest_cell_size(const BackgroundGrid<dim> &grid)
    {
      double h = 1e300;
      for (const auto &cell : grid.triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          for (unsigned int d = 0; d < dim; ++d)
            h = std::min(h, cell->extent_in_direction(d));
      return dealii::Utilities::MPI::min(h, grid.comm);
    }

    template struct BoundaryRegion<2>;
    template std::vector<ScalarCondition<2>>
    parse_scalar_conditions<2>(const std::string &, const std::string &, bool);
    template std::vector<ComponentCondition<2>>
    parse_component_conditions<2>(const std::string &, const std::string &);
    template std::vector<VectorCondition<2>>
    parse_vector_conditions<2>(const std::string &, const std::string &);
    template double
    smallest_cell_size<2>(const BackgroundGrid<2> &);
  } // namespace mpm
} // namespace frost
