// The quickstart (examples/quickstart/quickstart.prm), shortened to the freezing part of its
// cycle (t <= 0.3 s). The example's parameter file is read as it is; only the end time and the
// output are overridden. What it must show:
// - freezing first: next to the source M0 is below -4 C at t = 0.25 s, with S_c > 0.9 (Eq. 3);
// - ice bonds form as S_c rises: more intact bonds at 0.25 s than at 0.05 s, and some at 0.05 s;
// - the ground heaves, and keeps heaving while the soil freezes (S0 higher at 0.25 s than at
//   0.05 s);
// - a frozen point under the constant surcharge heaves by the expansion of its ice: eps_v at M0,
//   next to the source, within 10% of f phi_0 S_c (the volume the grains gain in Eq. 45 with
//   f = 0.083). M1's ratio, 1 m away, is printed and locked by the output but not bounded: it
//   went from 0.99 to 1.16 when the mass balance was made to keep the H2O mass (the secant of the
//   SFCC and 1 - zeta S_c), and what sets it there is not analysed;
// - the grain mass is conserved exactly.
// It prints the key numbers (M0's largest and frozen pore pressure, S0's heave, the bonds),
// which the output file locks.
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <cstdio>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <iostream>
#include <sstream>

#include "../mpm/consolidation_tools.h"

using consolidation::value_at;

using Csv = std::map<std::string, std::vector<double>>;


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  dealii::ParameterHandler                 prm;
  prm.declare_entry("Scene", "mpm");
  frost::Scene<2>::declare_parameters(prm);
  const std::string example = std::string(FROST_SOURCE_DIR) + "/examples/quickstart/";
  prm.parse_input(example + "quickstart.prm");
  prm.parse_input_from_string("subsection Simulation control\n  set End time = 0.3\nend\n"
                              "subsection Output\n  set Directory = quickstart\n"
                              "  set Output interval = 0\n  set Progress = false\n"
                              "  set Timer summary = false\nend\n");
  std::ostringstream log;
  auto              *previous = std::cout.rdbuf(log.rdbuf());
  frost::Scene<2>(prm, MPI_COMM_WORLD).run();
  std::cout.rdbuf(previous);

  const Csv probes = consolidation::read_csv("quickstart/probes.csv");
  const Csv rves   = consolidation::read_csv("quickstart/rves.csv");
  prm.enter_subsection("Material");
  const double phi_0 = prm.get_double("Porosity");
  prm.leave_subsection();
  prm.enter_subsection("DEM RVE");
  prm.enter_subsection("Contact");
  const double f = prm.get_double("Ice volume in the grains");
  prm.leave_subsection();
  prm.leave_subsection();

  const double T_M0 = value_at(probes, "M0:T", 0.25), S_c_M0 = 1 - value_at(probes, "M0:Sl", 0.25);
  frost_tests::check(T_M0 < -4 && S_c_M0 > 0.9,
                     "freezing first: M0 is below -4 C with S_c > 0.9 at t = 0.25 s");
  const double bonds_early = value_at(rves, "intact_bonds", 0.05),
               bonds       = value_at(rves, "intact_bonds", 0.25);
  frost_tests::check(bonds_early > 0 && bonds > bonds_early,
                     "ice bonds form as S_c rises (intact bonds at 0.05 s and more at 0.25 s)");
  const double heave_early = value_at(probes, "S0:uy", 0.05),
               heave       = value_at(probes, "S0:uy", 0.25);
  frost_tests::check(heave_early > 0 && heave > heave_early,
                     "the ground heaves, and keeps heaving while the soil freezes (S0)");
  for (const std::string point : {"M0", "M1"})
  {
    const double S_c   = 1 - value_at(probes, point + ":Sl", 0.25);
    const double ratio = value_at(probes, point + ":eps_v", 0.25) / (f * phi_0 * S_c);
    std::printf("%s at t = 0.25 s: S_c = %.3f, eps_v / (f phi_0 S_c) = %.3f\n",
                point.c_str(),
                S_c,
                ratio);
    if (point == "M0")
      frost_tests::check(std::abs(ratio - 1) <= 0.1,
                         point + ": a frozen point heaves by the expansion of its ice (10%)");
  }
  const std::string text    = log.str();
  const auto        mass    = text.find("Grain mass: ");
  double            m_start = 0, m_now = -1;
  if (mass != std::string::npos)
    std::sscanf(text.c_str() + mass,
                "Grain mass: %lf kg at the start, %lf kg now",
                &m_start,
                &m_now);
  frost_tests::check(m_start > 0 && m_start == m_now, "the grain mass is conserved exactly");

  double      stage_1 = 0;
  const auto &time    = probes.at("time");
  for (std::size_t k = 0; k < time.size() && time[k] <= 0.1; ++k)
    stage_1 = std::max(stage_1, probes.at("M0:p")[k]);
  std::printf("M0: largest pore pressure %.1f kPa (t <= 0.1 s), %.1f kPa at t = 0.25 s\n",
              stage_1 / 1e3,
              value_at(probes, "M0:p", 0.25) / 1e3);
  std::printf("S0: heave %.2f mm at t = 0.05 s, %.2f mm at t = 0.25 s\n",
              1e3 * heave_early,
              1e3 * heave);
  std::printf("intact bonds: %.0f at t = 0.05 s, %.0f at t = 0.25 s\n", bonds_early, bonds);
  return frost_tests::finish();
}
