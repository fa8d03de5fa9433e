// The undrained compression wave of the mixture against d'Alembert's solution, and the damping the
// semi-implicit pressure step gives it. The column of the undrained limit (k_a = 1e-14 m/s, 1 m,
// fixed bottom, 10 kPa put on its top at t = 0) carries a wave at c_u = sqrt((M + K_l / n_l) /
// rho): at the bottom the pressure is a square wave between 0 and 2 p_u, p_u = q / (1 + n_l M /
// K_l), that arrives at H / c_u and has the period T = 4 H / c_u. The pressure is implicit in the
// step, so each step multiplies a mode of frequency omega by 1 / sqrt(1 + (omega dt)^2), as
// backward Euler does: over one period the fundamental keeps (1 + (omega dt)^2)^(-T / (2 dt)). The
// thaw-onset pressures of the freeze-thaw scenes ring at this wave when dt is well below its period
// (doc/extremes.md).
#include <cmath>
#include <complex>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>
#include <vector>

#include "consolidation_tools.h"

namespace
{
  using namespace consolidation;

  struct Wave
  {
    std::vector<double> up_crossings; ///< times at which the bottom pressure rises through p_u
    std::vector<double> amplitude;    ///< the fundamental's amplitude in each period, over p_u
    double              mean = 0;     ///< the bottom pressure's mean over periods 2 to 5, over p_u
  };

  Wave
  run(const double dt, const double p_u, const double period)
  {
    const std::string dir = "wave_dt" + frost_tests::sig(dt, 2);
    std::ofstream(dir + ".prm") << column(dir,
                                          10e3,
                                          0,
                                          7 * period,
                                          dt,
                                          "",
                                          "subsection Output\n  set Probe interval = 1e-5\nend\n",
                                          1e-14);
    const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " " + dir + ".prm");
    frost_tests::check(r.status == 0, "the column runs at dt = " + frost_tests::sig(dt, 2) + " s");
    auto        probes = read_csv(dir + "/probes.csv");
    const auto &t      = probes["time"];
    const auto &p      = probes["z10:p"];
    Wave        w;
    for (std::size_t k = 1; k < t.size(); ++k)
      if (p[k - 1] < p_u && p[k] >= p_u)
        w.up_crossings.push_back(t[k - 1] +
                                 (p_u - p[k - 1]) / (p[k] - p[k - 1]) * (t[k] - t[k - 1]));
    for (unsigned int j = 0; j < 6; ++j)
    {
      std::complex<double> c = 0;
      unsigned int         n = 0;
      for (std::size_t k = 0; k < t.size(); ++k)
        if (t[k] >= j * period && t[k] < (j + 1) * period)
        {
          c += (p[k] - p_u) * std::exp(std::complex<double>(0, -2 * M_PI * t[k] / period));
          ++n;
        }
      w.amplitude.push_back(2 * std::abs(c) / n / p_u);
    }
    unsigned int n = 0;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= period && t[k] < 5 * period)
      {
        w.mean += p[k] / p_u;
        ++n;
      }
    w.mean /= n;
    return w;
  }
} // namespace

int
main()
{
  const double n_l = phi, rho = (1 - phi) * rho_s + phi * rho_l;
  const double c_u = std::sqrt((M + K_l / n_l) / rho), p_u = 10e3 / (1 + n_l * M / K_l);
  const double period = 4 * h / c_u, omega = 2 * M_PI / period;
  // The bottom probe is the lowest point, 0.005 m above the bottom.
  const double arrival = (h - 0.005) / c_u;
  std::cout << "c_u = " << frost_tests::sig(c_u, 6)
            << " m/s, T = 4 H / c_u = " << frost_tests::sig(period, 6)
            << " s, p_u = " << frost_tests::sig(p_u, 6) << " Pa" << std::endl;

  // A step far below the period: the wave as d'Alembert has it.
  const Wave fine = run(4e-6, p_u, period);
  if (frost_tests::check(fine.up_crossings.size() >= 5, "dt = 4e-6 s: the wave comes back 4 times"))
  {
    frost_tests::check_close("dt = 4e-6 s: arrival at the bottom point, against (H - 0.005) / c_u",
                             fine.up_crossings[0],
                             arrival,
                             0.03,
                             0,
                             3);
    frost_tests::check_close("dt = 4e-6 s: mean period over 4 returns, against 4 H / c_u",
                             (fine.up_crossings[4] - fine.up_crossings[0]) / 4,
                             period,
                             0.01,
                             0,
                             3);
  }
  // A square wave between 0 and 2 p_u has the fundamental 4 / pi p_u.
  frost_tests::check_close("dt = 4e-6 s: fundamental in the first period, against 4 / pi",
                           fine.amplitude[0],
                           4 / M_PI,
                           0.05,
                           0,
                           3);
  frost_tests::check_close("dt = 4e-6 s: mean bottom pressure over periods 2-5, against p_u",
                           fine.mean,
                           1,
                           0.02,
                           0,
                           3);

  // Steps of 1/100 and 1/50 of the period: the decay per period that backward Euler gives.
  for (const double dt : {1.6e-5, 3.2e-5})
  {
    const Wave   w    = run(dt, p_u, period);
    const double kept = std::pow(1 + omega * omega * dt * dt, -period / (2 * dt));
    double       sum  = 0;
    for (unsigned int j = 1; j < 5; ++j)
      sum += std::log(w.amplitude[j + 1] / w.amplitude[j]);
    const double measured = std::exp(sum / 4);
    std::cout << "dt = " << frost_tests::sig(dt, 2) << " s: kept per period "
              << frost_tests::sig(measured, 2) << ", backward Euler " << frost_tests::sig(kept, 3)
              << std::endl;
    frost_tests::check(
        std::abs(measured - kept) <= 0.03,
        "dt = " + frost_tests::sig(dt, 2) +
            " s: the decay per period over periods 2-6 is backward Euler's, to 0.03");
    if (w.up_crossings.size() >= 3)
      frost_tests::check_close("dt = " + frost_tests::sig(dt, 2) + " s: period, against 4 H / c_u",
                               (w.up_crossings[2] - w.up_crossings[0]) / 2,
                               period,
                               0.02,
                               0,
                               3);
    else
      frost_tests::check(false, "dt = " + frost_tests::sig(dt, 2) + " s: the wave comes back");
  }
  return frost_tests::finish();
}
