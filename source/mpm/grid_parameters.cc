#include <frost/base/input_error.h>
#include <frost/mpm/grid_parameters.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

namespace frost
{
  namespace mpm
  {
    template <int dim>
    void
    GridParameters<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      const std::string zeros = dim == 2 ? "0, 0" : "0, 0, 0";
      const std::string ones  = dim == 2 ? "1, 1" : "1, 1, 1";
      prm.enter_subsection("Grid");
      prm.declare_entry("Lower corner",
                        zeros,
                        dealii::Patterns::List(dealii::Patterns::Double(), dim, dim),
                        "Coordinates of the lower-left corner of the background grid (m).");
      prm.declare_entry("Upper corner",
                        ones,
                        dealii::Patterns::List(dealii::Patterns::Double(), dim, dim),
                        "Coordinates of the upper-right corner of the background grid (m).");
      prm.declare_entry("Cells",
                        ones,
                        dealii::Patterns::List(dealii::Patterns::Integer(1), dim, dim),
                        "Number of cells in each coordinate direction before refinement.");
      prm.declare_entry("Global refinements",
                        "0",
                        dealii::Patterns::Integer(0, 12),
                        "Number of uniform refinements of the initial grid.");
      prm.declare_entry(
          "Rank-independent results",
          "true",
          dealii::Patterns::Bool(),
          "Sum the points' contributions to the nodes exactly (each rounded to a multiple of a "
          "power of two, at most 1.1e-13 of the largest contribution; up to 512 points may reach a "
          "node) and solve the pressure Poisson "
          "equation on rank 0 in a numbering of the nodes by position, so that a run gives "
          "bitwise the same results on any number of ranks. If false, the equation is solved "
          "distributed (for grids too large for one rank's solver) and results differ between "
          "rank counts by round-off and the solver tolerance (doc/design_decisions.md).");
      AdaptiveRefinementParameters::declare_parameters(prm);
      prm.leave_subsection();
    }


    template <int dim>
    void
    GridParameters<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Grid");
      const auto lo = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get("Lower corner")));
      const auto hi = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get("Upper corner")));
      const auto n =
          dealii::Utilities::string_to_int(dealii::Utilities::split_string_list(prm.get("Cells")));
      global_refinements = prm.get_integer("Global refinements");
      rank_independent   = prm.get_bool("Rank-independent results");
      adaptive.parse_parameters(prm, global_refinements, dim);
      prm.leave_subsection();
      for (unsigned int d = 0; d < dim; ++d)
      {
        lower[d] = lo[d];
        upper[d] = hi[d];
        cells[d] = n[d];
        if (!(upper[d] > lower[d]))
          throw InputError("Entries 'Grid/Lower corner' and 'Grid/Upper corner': the upper corner "
                           "must exceed the lower corner in every coordinate (coordinate " +
                           std::to_string(d) + " has " + std::to_string(lower[d]) +
                           " >= " + std::to_string(upper[d]) + ").");
      }
    }

    template struct GridParameters<2>;
    template struct GridParameters<3>;
  } // namespace mpm
} // namespace frost
