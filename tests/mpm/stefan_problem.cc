// The two-phase Stefan problem: a steep SFCC (P0 = 1e3 Pa, lambda = 0.9: S_l falls from 1 to
// 0.002 between 0 and -0.002 C) turns the freezing column into the sharp-front limit. Liquid at
// +2 C, the top held at -5 C from t = 0 (9 m deep, 0.2 m cells, 2 x 2 points per cell, GIMP,
// APIC, dt = 1e-4 s; the heat reaches the bottom only after t = 0.2 s). Against Neumann's
// similarity solution X(t) = 2 Lambda sqrt(alpha_f t):
// - the independent enthalpy reference (0.05 m) puts its front within 0.01 m of X(t): the
//   reference converges to the sharp-front limit;
// - Frost's front is within one point spacing (0.1 m) of X(t), and every point's temperature
//   within 0.25 C of Neumann's (the reference at 0.05 m is within 0.16 C: near a sharp front an
//   enthalpy method's temperature steps as the front passes each node).
#include <freezing_column.h>
#include <frost_tests.h>

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  using Layout = frost::mpm::PropertyLayout<2>;
  freezing_column::Case c;
  c.reference_cells     = 180;
  c.P0                  = 1e3;
  c.lambda              = 0.9;
  c.initial_temperature = "2";
  c.reference_T0        = 2;
  const frost_reference::NeumannStefan neumann(freezing_column::reference_material(c), -5, 2);
  std::cout << "Neumann: Lambda = " << frost_tests::sig(neumann.Lambda, 4) << std::endl;

  std::vector<double> error_frost, error_reference;
  const auto          observe = [&](const double                         t,
                           const frost::mpm::MaterialPoints<2> &points,
                           const frost_reference::Solver       &reference)
  {
    double e_f = 0, e_r = 0;
    for (const auto &p : points.particle_handler)
    {
      const double y = p.get_location()[1], T_N = neumann.temperature(c.H - y, t);
      e_f = freezing_column::worst(e_f, std::abs(p.get_properties()[Layout::temperature] - T_N));
      e_r = freezing_column::worst(e_r, std::abs(reference.temperature_at(y) - T_N));
    }
    error_frost.push_back(e_f);
    error_reference.push_back(e_r);
  };
  unsigned int k = 0;
  for (const auto &s : freezing_column::run(c, {0.05, 0.1, 0.2}, observe))
  {
    const double      X  = neumann.front(s.time);
    const std::string at = "t = " + frost_tests::sig(s.time, 2) + " s: ";
    frost_tests::check(std::abs(s.front_ref - X) <= 0.01,
                       at + "reference front " + frost_tests::sig(s.front_ref, 3) + " m, Neumann " +
                           frost_tests::sig(X, 3) + " m (within 0.01 m)");
    frost_tests::check(std::abs(s.front - X) <= 0.1,
                       at + "Frost's front " + frost_tests::sig(s.front, 3) +
                           " m (within 0.1 m of Neumann's)");
    frost_tests::check(error_frost[k] <= 0.25,
                       at + "largest |T - T_Neumann|: Frost " +
                           frost_tests::sig(error_frost[k], 2) + " C <= 0.25 C, reference " +
                           frost_tests::sig(error_reference[k], 2) + " C");
    ++k;
  }
  return frost_tests::finish();
}
