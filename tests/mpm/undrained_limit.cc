// The undrained limit of the semi-implicit scheme: with k_a = 1e-14 m/s the same time step as the
// drained column (1e-4 s) runs stably, and the pore pressure takes the whole load: after the
// undrained wave has crossed the column a few times it equals q / (1 + n_l M / K_l) at every
// point deeper than 0.2 m, and it stays there without oscillating. The drained top keeps p = 0 in
// a layer sqrt(c t) ~ 1e-6 m thick, far thinner than a cell: the grid shows it as a disturbance
// over the top 6 cells, bounded here by 10% of the load (doc/mpm.md). An explicit scheme would need
// dt < h / c_undrained = 8e-6 s here.
#include <algorithm>
#include <cmath>
#include <frost_test_paths.h>
#include <frost_tests.h>
#include <fstream>

#include "consolidation_tools.h"

int
main()
{
  using namespace consolidation;
  const double q = 10e3;
  std::ofstream("undrained.prm") << column("undrained", q, 0, 0.05, 1e-4, "0.05", "", 1e-14);
  const auto r = frost_tests::run_command(std::string(FROST_EXECUTABLE) + " undrained.prm");
  frost_tests::check(r.status == 0, "the undrained column runs at dt = 1e-4 s");
  const double p_u = q / (1 + phi * M / K_l);
  std::cout << "undrained pressure q / (1 + n_l M / K_l) = " << frost_tests::sig(p_u, 8) << " Pa"
            << std::endl;

  auto   probes = read_csv("undrained/probes.csv");
  double late = 0, settled = 0, peak = 0;
  for (std::size_t k = 0; k < probes["time"].size(); ++k)
    for (const char *name : {"z04:p", "z10:p"})
    {
      const double dev = std::abs(probes[name][k] - p_u);
      peak             = std::max(peak, probes[name][k]);
      if (probes["time"][k] >= 0.01 - 1e-12)
        late = std::max(late, dev);
      if (probes["time"][k] >= 0.02 - 1e-12)
        settled = std::max(settled, dev);
    }
  frost_tests::check(std::isfinite(peak) && peak < 2 * q,
                     "bounded: the pressure never exceeds twice the load");
  frost_tests::check(late <= 2e-3 * p_u, "from t = 0.01 s the probes are within 0.2% of it");
  frost_tests::check(settled <= 1e-5 * p_u,
                     "from t = 0.02 s they are within 1e-5 of it, without oscillation");

  auto         points = read_csv("undrained/particles_t=0.05.csv");
  double       worst  = 0;
  double       near   = 0;
  unsigned int n      = 0;
  for (std::size_t k = 0; k < points["p"].size(); ++k)
    if (points["y"][k] - points["uy"][k] < 0.8)
    {
      worst = std::max(worst, std::abs(points["p"][k] - p_u));
      ++n;
    }
    else
      near = std::max(near, points["p"][k]);
  frost_tests::check(n == 160 && worst <= 1e-5 * p_u,
                     "at t = 0.05 s every point deeper than 0.2 m carries it to 1e-5 (no "
                     "checkerboard)");
  frost_tests::check(near <= 1.1 * p_u, "next to the drained top the pressure stays below 1.1 p_u");
  return frost_tests::finish();
}
