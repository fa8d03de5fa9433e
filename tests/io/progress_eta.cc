// The ETA of the progress line is the remaining simulated time at the mean rate since the run's
// loop began. A restarted run, or one with a preparation stage before t = 0, must count its rate
// from where it started: dividing by the time since t = 0 made the ETA of a restart far too
// short.
#include <frost/io/progress.h>

#include <deal.II/base/conditional_ostream.h>

#include <chrono>
#include <cmath>
#include <frost_tests.h>
#include <sstream>
#include <string>
#include <thread>

int
main()
{
  std::ostringstream         text;
  dealii::ConditionalOStream out(text, true);
  using frost_tests::check_close;

  // From t = 0: 10 s of wall time for 1 s of 5 leaves 40 s.
  const frost::ProgressReporter from_zero(out, 0.0, 5.0);
  check_close("ETA from t = 0 after 1 of 5 s in 10 s", from_zero.eta(1.0, 10.0), 40.0, 1e-12);

  // A restart at t = 1.25: 10 s of wall time for the 0.25 s since, 3.5 s to go, leaves 140 s.
  const frost::ProgressReporter restart(out, 1.25, 5.0);
  check_close("ETA of a restart at t = 1.25 after 0.25 s in 10 s",
              restart.eta(1.5, 10.0),
              140.0,
              1e-12);

  // A preparation stage from t = -0.5: 6 s for 0.6 s of simulated time, 4.9 s to go, leaves 49 s.
  const frost::ProgressReporter preparation(out, -0.5, 5.0);
  check_close("ETA with a preparation stage from t = -0.5", preparation.eta(0.1, 6.0), 49.0, 1e-12);

  // No simulated time yet, or past the end: no ETA.
  check_close("ETA before any simulated time", preparation.eta(-0.5, 3.0), 0.0, 0.0, 1.0);
  check_close("ETA at the end", preparation.eta(5.0, 3.0), 0.0, 0.0, 1.0);

  // The printed line carries the same ETA: a forced update 1 s of wall time after construction at
  // t = 2, at t = 2.5 (the rate from t = 0 would give an ETA of 1 s, not 5).
  frost::ProgressReporter progress(out, 2.0, 5.0);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  progress.update(7, 2.5, 0.1, true);
  const std::string line  = text.str();
  const auto        pos   = line.find("ETA");
  const auto        pos_w = line.find("wall");
  const bool        found = pos != std::string::npos && pos_w != std::string::npos;
  frost_tests::check(found, "the progress line prints wall and ETA");
  if (found)
  {
    const double wall = std::stod(line.substr(pos_w + 4));
    const double eta  = std::stod(line.substr(pos + 3));
    frost_tests::check(wall >= 1.0 - 0.05, "the printed wall time counts from the construction");
    // eta = wall * (5 - 2.5) / (2.5 - 2) = 5 wall. Each is printed to 0.1 s: 5 * 0.05 + 0.05.
    frost_tests::check(std::abs(eta - 5.0 * wall) <= 0.3 + 1e-12,
                       "the printed ETA is 5 times the printed wall time (to the printed digits)");
  }
  return frost_tests::finish();
}
