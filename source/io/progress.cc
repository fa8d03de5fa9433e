#include <frost/io/progress.h>

#include <cstdio>

namespace frost
{
  ProgressReporter::ProgressReporter(dealii::ConditionalOStream &out,
                                     const double                start_time,
                                     const double                end_time,
                                     const double                min_seconds)
      : out(out)
      , start_time(start_time)
      , end_time(end_time)
      , min_seconds(min_seconds)
  {
    wall.start();
  }


  double
  ProgressReporter::eta(const double time, const double elapsed) const
  {
    const double done = time - start_time;
    if (!(done > 0))
      return 0.0;
    const double remaining = elapsed * (end_time - time) / done;
    return remaining > 0 ? remaining : 0.0;
  }


  void
  ProgressReporter::update(const unsigned int step,
                           const double       time,
                           const double       dt,
                           const bool         force,
                           const std::string &note)
  {
    const double elapsed = wall.wall_time();
    if (!force && elapsed - last_print < min_seconds)
      return;
    last_print = elapsed;
    char line[256];
    std::snprintf(line,
                  sizeof(line),
                  "step %8u  t = %.6e s  dt = %.3e s  wall %9.1f s  ETA %9.1f s%s%s\n",
                  step,
                  time,
                  dt,
                  elapsed,
                  eta(time, elapsed),
                  note.empty() ? "" : "  ",
                  note.c_str());
    out << line << std::flush;
  }
} // namespace frost
