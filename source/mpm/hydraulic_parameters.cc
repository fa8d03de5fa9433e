#include <frost/base/input_error.h>
#include <frost/mpm/hydraulic_parameters.h>

#include <deal.II/base/parameter_handler.h>

namespace frost
{
  namespace mpm
  {
    template <int dim>
    void
    HydraulicParameters<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Hydraulics");
      prm.declare_entry("Enabled",
                        "false",
                        dealii::Patterns::Bool(),
                        "Solve Darcy flow of the pore liquid with the pressure Poisson equation "
                        "(Eq. 17). If false, the liquid moves with the solid, the pore pressure "
                        "stays as it is and no matrix is assembled.");
      prm.declare_entry("Pore pressure",
                        "",
                        dealii::Patterns::Anything(),
                        "Prescribed pore pressure (Pa, Eq. 9), i.e. drained boundaries: 'REGION: "
                        "EXPR; ...', e.g. 'top: 0'. Elsewhere the boundary is impermeable to the "
                        "pressure increment (zero normal gradient) and impermeable: the liquid's "
                        "normal velocity is the solid's. A free surface inside the grid (room "
                        "for heave) is drained through the nodes at and above it, e.g. "
                        "'where(y > 9 - 1e-9): 0', which its points reach as it rises.");
      prm.declare_entry("Liquid velocity",
                        "",
                        dealii::Patterns::Anything(),
                        "Prescribed liquid velocity components (m/s, Eq. 8), e.g. 'bottom: y = 0' "
                        "for an impermeable fixed base: 'REGION: x = EXPR, y = EXPR; ...'.");
      prm.declare_entry("Liquid traction",
                        "",
                        dealii::Patterns::Anything(),
                        "Liquid traction n . (-n_l p I) (Pa, Eq. 12) on faces: 'REGION: EXPR_x, "
                        "EXPR_y; ...'.");
      prm.declare_entry("Solver tolerance",
                        "1e-10",
                        dealii::Patterns::Double(0, 1),
                        "Relative residual at which CG stops on the pressure Poisson equation.");
      prm.declare_entry("Maximum iterations",
                        "1000",
                        dealii::Patterns::Integer(1),
                        "CG iterations after which the pressure solve is an error.");
      prm.declare_entry("Pressure transfer",
                        "APIC",
                        dealii::Patterns::Selection("APIC|FLIP"),
                        "Grid-to-point transfer of the pore pressure. APIC: each point carries a "
                        "pressure gradient, the grid takes p + grad p . (x_I - x_p) and the points "
                        "take the new grid field and its gradient (exact for linear fields, no "
                        "noise within cells). FLIP: the points add the interpolated increments; "
                        "modes the grid cannot see then stay on the points, and they grow when "
                        "points cross cells (doc/mpm.md).");
      prm.declare_entry("Reuse AMG",
                        "true",
                        dealii::Patterns::Bool(),
                        "Keep the AMG hierarchy (Trilinos ML) while the set of nodes with material "
                        "and the pressure constraints do not change; if false, it is rebuilt every "
                        "step.");
      prm.leave_subsection();
    }


    template <int dim>
    void
    HydraulicParameters<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Hydraulics");
      enabled                  = prm.get_bool("Enabled");
      tolerance                = prm.get_double("Solver tolerance");
      max_iterations           = prm.get_integer("Maximum iterations");
      reuse_amg                = prm.get_bool("Reuse AMG");
      const std::string p_text = prm.get("Pore pressure");
      const std::string v_text = prm.get("Liquid velocity");
      const std::string t_text = prm.get("Liquid traction");
      prm.leave_subsection();
      pore_pressure   = parse_scalar_conditions<dim>(p_text, "Hydraulics/Pore pressure", true);
      liquid_velocity = parse_component_conditions<dim>(v_text, "Hydraulics/Liquid velocity");
      liquid_traction = parse_vector_conditions<dim>(t_text, "Hydraulics/Liquid traction");
    }

    template struct HydraulicParameters<2>;
  } // namespace mpm
} // namespace frost
