#include <frost/base/input_error.h>
#include <frost/mpm/mechanics_parameters.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

namespace frost
{
  namespace mpm
  {
    template <int dim>
    void
    MechanicsParameters<dim>::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Mechanics");
      prm.declare_entry("Enabled",
                        "false",
                        dealii::Patterns::Bool(),
                        "Solve the momentum balance of the mixture (Eqs. 4-5). If false, the "
                        "solid skeleton stays in place and its stress as it is, at no cost.");
      prm.declare_entry("Gravity",
                        dim == 2 ? "0, 0" : "0, 0, 0",
                        dealii::Patterns::List(dealii::Patterns::Double(), dim, dim),
                        "Body force per unit mass b (m/s^2). The paper's examples neglect it "
                        "(doc/paper_notes.md).");
      prm.declare_entry("Solid velocity",
                        "",
                        dealii::Patterns::Anything(),
                        "Prescribed solid velocity components (m/s, Eq. 8): 'REGION: x = EXPR, "
                        "y = EXPR; ...' with REGION left, right, bottom, top, a boundary id 0-3 "
                        "or segment(x0, y0, x1, y1), e.g. 'bottom: x = 0, y = 0; left: x = 0'.");
      prm.declare_entry("Traction",
                        "",
                        dealii::Patterns::Anything(),
                        "Mixture traction n . sigma (Pa, Eq. 11) on faces: 'REGION: EXPR_x, "
                        "EXPR_y; ...', e.g. 'top: 0, -100e3'. It acts on the material's surface "
                        "facing that face of the grid: the face itself, or the free surface of "
                        "a 'Material points/Region' that leaves room beyond it (the surface "
                        "points' domain faces with no material between them and the grid's "
                        "face). Faces in no list are traction free.");
      prm.declare_entry("FLIP fraction",
                        "1",
                        dealii::Patterns::Double(0, 1),
                        "Grid-to-point transfer of the solid and liquid velocities: 1 FLIP "
                        "(increments), 0 PIC (interpolated values, dissipative).");
      prm.declare_entry("Allow unstable time step",
                        "false",
                        dealii::Patterns::Bool(),
                        "Run even if the time step exceeds the p-wave limit of Eq. 20.");
      prm.leave_subsection();
    }


    template <int dim>
    void
    MechanicsParameters<dim>::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Mechanics");
      enabled      = prm.get_bool("Enabled");
      const auto g = dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get("Gravity")));
      for (unsigned int d = 0; d < dim; ++d)
        gravity[d] = g[d];
      flip_fraction                   = prm.get_double("FLIP fraction");
      allow_unstable_step             = prm.get_bool("Allow unstable time step");
      const std::string velocity_text = prm.get("Solid velocity");
      const std::string traction_text = prm.get("Traction");
      prm.leave_subsection();
      solid_velocity = parse_component_conditions<dim>(velocity_text, "Mechanics/Solid velocity");
      traction       = parse_vector_conditions<dim>(traction_text, "Mechanics/Traction");
    }

    template struct MechanicsParameters<2>;
  } // namespace mpm
} // namespace frost
