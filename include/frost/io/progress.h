#pragma once

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <string>

namespace frost
{
  /**
   * The progress line of a run: step, simulated time, time step, wall time and an ETA from the
   * mean wall time per simulated second so far. Printed on rank 0 at most every
   * @p min_seconds of wall time (and always for the last step), so that it never dominates a run.
   *
   * Wall time and the rate count from the reporter's construction at simulated time
   * @p start_time: a restarted run, or one with a preparation stage before t = 0, would otherwise
   * divide its wall time by the whole simulated time since t = 0 and report an ETA far too short.
   */
  class ProgressReporter
  {
  public:
    ProgressReporter(dealii::ConditionalOStream &out,
                     double                      start_time,
                     double                      end_time,
                     double                      min_seconds = 2.0);

    /// Prints the line if it is due (or @p force), with @p note (e.g. a model's "RVEs 120 of
    /// 10800") at its end.
    void
    update(unsigned int       step,
           double             time,
           double             dt,
           bool               force = false,
           const std::string &note  = {});

    /// The ETA in seconds for the run at simulated time @p time after @p elapsed seconds of wall
    /// time since construction: the remaining simulated time at the mean rate so far, 0 before any
    /// simulated time has passed.
    double
    eta(double time, double elapsed) const;

  private:
    dealii::ConditionalOStream &out;
    double                      start_time;
    double                      end_time;
    double                      min_seconds;
    dealii::Timer               wall;
    double                      last_print = -1e300;
  };
} // namespace frost
