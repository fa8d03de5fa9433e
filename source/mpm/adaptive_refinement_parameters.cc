#include <frost/base/expression.h>
#include <frost/base/input_error.h>
#include <frost/mpm/adaptive_refinement_parameters.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <algorithm>

namespace frost
{
  namespace mpm
  {
    using dealii::Patterns::Bool;
    using dealii::Patterns::Double;
    using dealii::Patterns::Integer;

    namespace
    {
      const char *const indicator_names =
          "temperature gradient|ice saturation band|ice saturation gradient|strain|region|"
          "level function|pore pressure gradient";

      std::string
      number(const double v)
      {
        char text[40];
        std::snprintf(text, sizeof(text), "%g", v);
        return text;
      }
    } // namespace


    bool
    AdaptiveRefinementParameters::uses(const Indicator i) const
    {
      return std::find(indicators.begin(), indicators.end(), i) != indicators.end();
    }


    void
    AdaptiveRefinementParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Adaptive refinement");
      prm.declare_entry(
          "Indicators",
          "",
          dealii::Patterns::MultipleSelection(indicator_names),
          "What refines a cell (any of them; empty: the grid does not adapt). Each is evaluated "
          "from the material points in the cell, so that the grid does not depend on the number "
          "of ranks. temperature gradient: (largest - smallest T of the cell's points) / the "
          "cell's size above 'Temperature gradient'; ice saturation band: a point's S_c inside "
          "'Ice saturation band' (the front); ice saturation gradient: the same difference of "
          "S_c above 'Ice saturation gradient'; strain: a point's accumulated strain norm "
          "sqrt(e:e) above 'Strain'; region: 'Region' nonzero at the cell's centre; level "
          "function: the cell's level below 'Level function' at its centre; pore pressure "
          "gradient: the difference of p across the cell's points over its size above 'Pore "
          "pressure gradient' (a drained boundary's layer, a consolidation front). The gradient "
          "indicators need 'Material points/Points per cell direction' of 2 or more.");
      prm.declare_entry("Temperature gradient",
                        "5",
                        Double(0),
                        "Threshold of the temperature-gradient indicator (C/m).");
      prm.declare_entry("Ice saturation band",
                        "0.02, 0.98",
                        dealii::Patterns::List(Double(0, 1), 2, 2),
                        "Lower and upper S_c of the front band (indicator ice saturation band).");
      prm.declare_entry("Ice saturation gradient",
                        "0.5",
                        Double(0),
                        "Threshold of the ice-saturation-gradient indicator (1/m).");
      prm.declare_entry("Pore pressure gradient",
                        "1e5",
                        Double(0),
                        "Threshold of the pore-pressure-gradient indicator (Pa/m).");
      prm.declare_entry("Strain",
                        "1e-2",
                        Double(0),
                        "Threshold of the strain indicator (accumulated strain norm).");
      prm.declare_entry("Region",
                        "0",
                        dealii::Patterns::Anything(),
                        "Expression of x, y (, z) and t: cells whose centre it is nonzero at are "
                        "refined to 'Maximum level' (indicator region).");
      prm.declare_entry("Level function",
                        "0",
                        dealii::Patterns::Anything(),
                        "Expression of x, y (, z) and t (indicator level function): its value at "
                        "a cell's centre, rounded down and at most 'Maximum level', is the least "
                        "level that cell is refined to and kept at, so that different parts of "
                        "the grid can be held at different sizes (e.g. '(y > 8) * (1 + (x < 4))': "
                        "level 2 near x = 0 and 1 elsewhere above y = 8).");
      prm.declare_entry("Minimum level",
                        "0",
                        Integer(0, 12),
                        "No cell is coarsened below this level of the forest (0: the cells of "
                        "'Grid/Cells'). At most 'Grid/Global refinements'.");
      prm.declare_entry("Maximum level",
                        "0",
                        Integer(0, 12),
                        "No cell is refined beyond this level. At least 'Grid/Global "
                        "refinements', and above 'Minimum level' when an indicator is given.");
      prm.declare_entry("Coarsening fraction",
                        "0.5",
                        Double(0, 1),
                        "A cell is coarsened when every indicator is below this fraction of its "
                        "threshold (band and region: when none of its points is inside); the gap "
                        "keeps a cell from being refined and coarsened in turn.");
      prm.declare_entry("Interval",
                        "100",
                        Integer(1),
                        "The grid adapts after every this many time steps.");
      prm.declare_entry("Initial cycles",
                        "0",
                        Integer(0, 12),
                        "Adaptations before the first step: the points are generated, the grid "
                        "adapted to them, and the points generated anew on the adapted grid, so "
                        "that the first grid already resolves the initial fields and the region.");
      prm.declare_entry("Split points",
                        "true",
                        Bool(),
                        "Split each point of a refined cell into 2^dim, so that every cell keeps "
                        "'Points per cell direction'. The children share the parent's mass, "
                        "volume, heat content and water mass exactly and copy its state.");
      prm.declare_entry(
          "Merge points",
          "false",
          Bool(),
          "When cells are coarsened, merge the 2^dim points of each 1/k-th of a "
          "coarse cell (k = 'Points per cell direction') into one, so that every "
          "cell keeps its target: masses, volumes, grain volume, momentum and "
          "energy (with latent heat) are summed, the other fields averaged "
          "(doc/mpm.md). Points with an RVE merge with points with an RVE only, and the "
          "merged point goes on with one of their RVEs: that whose stress is nearest "
          "their mean, and takes its stress.");
      prm.declare_entry("Refine at fixed temperatures",
                        "true",
                        Bool(),
                        "Keep the cells with a node of 'Heat transfer/Fixed temperature' at the "
                        "maximum level, refined before the first step, whatever the indicators: a "
                        "point split there during the run keeps the temperature its cell had, "
                        "and the fixed node then cools (or heats) its children a second time "
                        "(doc/mpm.md).");
      prm.leave_subsection();
    }


    void
    AdaptiveRefinementParameters::parse_parameters(dealii::ParameterHandler &prm,
                                                   const unsigned int        global_refinements,
                                                   const int                 dim)
    {
      prm.enter_subsection("Adaptive refinement");
      indicators.clear();
      for (const auto &name : dealii::Utilities::split_string_list(prm.get("Indicators")))
        indicators.push_back(name == "temperature gradient"  ? Indicator::temperature_gradient
                             : name == "ice saturation band" ? Indicator::ice_saturation_band
                             : name == "ice saturation gradient"
                                 ? Indicator::ice_saturation_gradient
                             : name == "strain"         ? Indicator::strain
                             : name == "region"         ? Indicator::region
                             : name == "level function" ? Indicator::level_function
                                                        : Indicator::pore_pressure_gradient);
      temperature_gradient = prm.get_double("Temperature gradient");
      const auto band      = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get("Ice saturation band")));
      ice_saturation_band          = {{band[0], band[1]}};
      ice_saturation_gradient      = prm.get_double("Ice saturation gradient");
      strain                       = prm.get_double("Strain");
      pore_pressure_gradient       = prm.get_double("Pore pressure gradient");
      region                       = prm.get("Region");
      level_function               = prm.get("Level function");
      minimum_level                = prm.get_integer("Minimum level");
      maximum_level                = prm.get_integer("Maximum level");
      coarsening_fraction          = prm.get_double("Coarsening fraction");
      interval                     = prm.get_integer("Interval");
      initial_cycles               = prm.get_integer("Initial cycles");
      split_points                 = prm.get_bool("Split points");
      merge_points                 = prm.get_bool("Merge points");
      refine_at_fixed_temperatures = prm.get_bool("Refine at fixed temperatures");
      prm.leave_subsection();

      const std::string where = "Grid/Adaptive refinement/";
      // Parsed here, so that a bad expression stops the run before anything is built.
      if (dim == 2)
      {
        Expression<2>(region, where + "Region");
        Expression<2>(level_function, where + "Level function");
      }
      else
      {
        Expression<3>(region, where + "Region");
        Expression<3>(level_function, where + "Level function");
      }
      if (!(ice_saturation_band[0] < ice_saturation_band[1]))
        throw InputError("Entry '" + where +
                         "Ice saturation band' must name a lower S_c below "
                         "an upper one (have " +
                         number(ice_saturation_band[0]) + ", " + number(ice_saturation_band[1]) +
                         ").");
      if (!enabled())
        return;
      if (!(minimum_level < maximum_level))
        throw InputError("Entries '" + where + "Minimum level' and '" + where +
                         "Maximum level' are out of order: the minimum (" +
                         std::to_string(minimum_level) + ") must be below the maximum (" +
                         std::to_string(maximum_level) + ") when an indicator is given.");
      if (global_refinements < minimum_level || global_refinements > maximum_level)
        throw InputError("Entry 'Grid/Global refinements' (" + std::to_string(global_refinements) +
                         ") must lie between '" + where + "Minimum level' (" +
                         std::to_string(minimum_level) + ") and 'Maximum level' (" +
                         std::to_string(maximum_level) + "): the initial grid is at that level.");
    }
  } // namespace mpm
} // namespace frost
