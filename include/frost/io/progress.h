#pragma once

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

namespace frost
{
  /**
   * The progress line of a run: step, simulated time, time step, wall time and an ETA from the
   * mean wall time per simulated second so far. Printed on rank 0 at most every
   * @p min_seconds of wall time (and always for the last step), so that it never dominates a run.
   */
  class ProgressReporter
  {
  public:
    ProgressReporter(dealii::ConditionalOStream &out, double end_time, double min_seconds = 2.0);

    void
    update(unsigned int step, double time, double dt, bool force = false);

  private:
    dealii::ConditionalOStream &out;
    double                      end_time;
    double                      min_seconds;
    dealii::Timer               wall;
    double                      last_print = -1e300;
  };
} // namespace frost
