#include <frost/io/progress.h>

#include <cstdio>

namespace frost
{
  ProgressReporter::ProgressReporter(dealii::ConditionalOStream &out,
                                     const double                end_time,
                                     const double                min_seconds)
      : out(out)
      , end_time(end_time)
      , min_seconds(min_seconds)
  {
    wall.start();
  }


  void
  ProgressReporter::update(const unsigned int step,
                           const double       time,
                           const double       dt,
                           const bool         force)
  {
    const double elapsed = wall.wall_time();
    if (!force && elapsed - last_print < min_seconds)
      return;
    last_print       = elapsed;
    const double eta = time > 0 ? elapsed * (end_time - time) / time : 0.0;
    char         line[160];
    std::snprintf(line,
                  sizeof(line),
                  "step %8u  t = %.6e s  dt = %.3e s  wall %9.1f s  ETA %9.1f s\n",
                  step,
                  time,
                  dt,
                  elapsed,
                  eta > 0 ? eta : 0.0);
    out << line << std::flush;
  }
} // namespace frost
