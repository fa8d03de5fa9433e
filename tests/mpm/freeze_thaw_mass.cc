// Mass balance over a freeze-thaw cycle (Eq. 2): a box of saturated soil with rigid, impermeable
// walls is frozen through its left wall (T = -3 sin(2 pi t) C there) and thawed again. Nothing
// crosses the walls, and the walls hold the pore volume, so the water's expansion on freezing
// (zeta = 1 - rho_c / rho_l of the ice volume) can only compress the liquid: the pore pressure
// rises by dp = K_l zeta dV_ice / V_liquid (Eq. 2 with the storage n_l / K_l; thermal expansion
// switched off by 'Expansivity factor = 0'). With 0.8 of the pores frozen the pressure reaches
// hundreds of MPa, an extreme that the scheme must take. Checked, from a snapshot every 0.02 s:
// - over every interval the liquid's compression sum V n_l dp / K_l equals zeta dV_ice: the sum of
//   the mismatches stays within 1% of the sum of |zeta dV_ice| over the cycle;
// - after the thaw (no ice left) the pressure is back to zero within 1% of its peak, and the mass
//   of H2O, sum rho_l V phi [S_l (1 + p / K_l) + (1 - zeta) S_c], is back to its initial value
//   within 1% of the mass the ice's expansion displaced at the peak, rho_l zeta V_ice;
// - with 'Ice term of the mass balance = as printed' (1 - zeta n_c on div v_s, Eq. 2) the frozen
//   soil, which the uneven pressure deforms, loses H2O: the interval mismatch is more than three
//   times that of the H2O-conserving 1 - zeta S_c.
#include <algorithm>
#include <cmath>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "consolidation_tools.h"

namespace
{
  constexpr double rho_l = 1000, rho_c = 917, K_l = 2.2e9, zeta = 1 - rho_c / rho_l;

  struct Totals
  {
    double mass = 0, ice = 0, liquid = 0, p_mean = 0, p_max = -1e300;
  };

  /// @p t as the snapshot file names print it (%g).
  std::string
  g(const double t)
  {
    std::ostringstream s;
    s << t;
    return s.str();
  }

  struct Cycle
  {
    double mismatch = 0, end_pressure = 0, end_mass = 0, peak_ice = 0, peak_p = 0, pores = 0;
  };

  Totals
  totals(const std::map<std::string, std::vector<double>> &c)
  {
    Totals s;
    double volume = 0;
    for (std::size_t k = 0; k < c.at("V").size(); ++k)
    {
      const double V = c.at("V")[k], phi = c.at("phi")[k], S_l = c.at("Sl")[k], p = c.at("p")[k];
      s.mass += rho_l * V * phi * (S_l * (1 + p / K_l) + (1 - zeta) * (1 - S_l));
      s.ice += V * phi * (1 - S_l);
      s.liquid += V * phi * S_l;
      s.p_mean += V * p;
      volume += V;
      s.p_max = std::max(s.p_max, p);
    }
    s.p_mean /= volume;
    return s;
  }
  /// Runs the sealed box with the given 'Ice term of the mass balance' and measures the cycle.
  Cycle
  run(const std::string &name, const std::string &ice_term)
  {
    const std::string walls =
        "left: x = 0, y = 0; right: x = 0, y = 0; bottom: x = 0, y = 0; top: x = 0, y = 0";
    std::string times = "0";
    for (int k = 1; k <= 50; ++k)
      times += ", " + g(0.02 * k);
    std::ofstream(name + ".prm")
        << "set Scene = mpm\n"
        << "subsection Simulation control\n  set End time = 1\n  set Time step = 5e-4\nend\n"
        << "subsection Grid\n  set Upper corner = 1, 1\n  set Cells = 10, 10\nend\n"
        << "subsection Material points\n  set Initial temperature = 0\nend\n"
        << "subsection Material\n  set Phase change = true\n  set Expansivity factor = 0\n"
        << "  set Ice term of the mass balance = " << ice_term << "\n"
        << "  set Grain conductivity = 2.4e7\n  set Water conductivity = 0.6e7\n"
        << "  set Ice conductivity = 2.2e7\nend\n"
        << "subsection Mechanics\n  set Enabled = true\n  set Solid velocity = " << walls
        << "\nend\n"
        << "subsection Hydraulics\n  set Enabled = true\n  set Liquid velocity = " << walls
        << "\nend\n"
        << "subsection Heat transfer\n  set Enabled = true\n"
        << "  set Fixed temperature = left: -3 * sin(2 * pi * t)\nend\n"
        << "subsection Output\n  set Directory = " << name << "\n  set Overwrite = true\n"
        << "  set Progress = false\n  set Timer summary = false\n"
        << "  set Snapshot times = " << times << "\nend\n";
    const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " " + name + ".prm");
    frost_tests::check(r.status == 0, name + ": the sealed box runs a freeze-thaw cycle");

    std::vector<std::map<std::string, std::vector<double>>> snap;
    for (int k = 0; k <= 50; ++k)
      snap.push_back(consolidation::read_csv(name + "/particles_t=" + g(0.02 * k) + ".csv"));
    // Every snapshot lists the same points in the same order (sorted by id).
    Cycle  c;
    double mismatch = 0, expansion = 0;
    for (std::size_t k = 0; k + 1 < snap.size(); ++k)
    {
      const auto &a = snap[k], &b = snap[k + 1];
      double      compression = 0, d_ice = 0;
      for (std::size_t q = 0; q < a.at("V").size(); ++q)
      {
        const double n_l = 0.5 * (a.at("V")[q] * a.at("phi")[q] * a.at("Sl")[q] +
                                  b.at("V")[q] * b.at("phi")[q] * b.at("Sl")[q]);
        compression += n_l * (b.at("p")[q] - a.at("p")[q]) / K_l;
        d_ice += b.at("V")[q] * b.at("phi")[q] * (1 - b.at("Sl")[q]) -
                 a.at("V")[q] * a.at("phi")[q] * (1 - a.at("Sl")[q]);
      }
      mismatch += std::abs(compression - zeta * d_ice);
      expansion += std::abs(zeta * d_ice);
      const Totals s = totals(b);
      c.peak_ice     = std::max(c.peak_ice, s.ice);
      c.peak_p       = std::max(c.peak_p, s.p_max);
    }
    const Totals start = totals(snap.front()), end = totals(snap.back());
    c.mismatch     = mismatch / expansion;
    c.end_pressure = end.ice == 0 ? end.p_mean / c.peak_p : 1e300;
    c.end_mass     = (end.mass - start.mass) / (rho_l * zeta * c.peak_ice);
    c.pores        = start.liquid;
    return c;
  }
} // namespace


int
main()
{
  const Cycle c = run("sealed", "H2O conserving");
  std::cout << "largest ice volume " << frost_tests::sig(c.peak_ice, 3) << " m^2 of "
            << frost_tests::sig(c.pores, 4) << " m^2 of pores; largest pressure "
            << frost_tests::sig(c.peak_p, 2) << " Pa" << std::endl;
  frost_tests::check(c.peak_ice > 0.5 * c.pores,
                     "the box freezes: at its largest the ice fills more than half of the pores");
  frost_tests::check(c.mismatch < 0.01,
                     "sum over the intervals of |V n_l dp / K_l - zeta dV_ice| within 1% of sum "
                     "|zeta dV_ice|: " +
                         frost_tests::sig(c.mismatch, 2));
  frost_tests::check(std::abs(c.end_pressure) < 0.01,
                     "after the thaw no ice is left and the pressure is back to zero within 1% of "
                     "its peak: " +
                         frost_tests::sig(c.end_pressure, 2));
  frost_tests::check(std::abs(c.end_mass) < 0.01,
                     "the H2O mass is back to its initial value within 1% of rho_l zeta V_ice at "
                     "the peak: " +
                         frost_tests::sig(c.end_mass, 2));

  const Cycle printed = run("sealed_as_printed", "as printed");
  frost_tests::check(printed.mismatch > 3 * c.mismatch,
                     "with Eq. 2's 1 - zeta n_c the interval mismatch is more than three times "
                     "larger: " +
                         frost_tests::sig(printed.mismatch, 2));
  return frost_tests::finish();
}
