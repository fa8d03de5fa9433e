#pragma once

#include <cstddef>

namespace frost
{
  namespace dem
  {
    struct RveState;

    /**
     * The memory of the RVE a thread steps next, fetched into the caches while it steps the
     * current one. A coupled run steps thousands of RVE states one DEM step each in turn; none is
     * in the caches when its turn comes, and without this each step waited for its state's
     * cache lines (about a quarter of the DEM time, doc/dem.md, "Prefetching the next RVE").
     * Prefetching the whole state in one burst before the call does not help: the burst stalls
     * on the outstanding misses as the loads would. The contact loop therefore issues two lines
     * of the queued state per pair, so that the fetches overlap with its arithmetic.
     *
     * A prefetch changes no value: results are bitwise those without it. The queue belongs to
     * one thread, holds addresses only, and is emptied at the end of the pair loop that consumes
     * it, so that it never outlives the step it was queued for.
     */
    class PrefetchQueue
    {
    public:
      /// Queues the arrays of @p next, in the order its next step reads them.
      void
      set(const RveState &next);

      /// Drops what is left.
      void
      clear()
      {
        n_ranges = current = 0;
        line = end = nullptr;
      }

      /// Prefetches the next queued cache line, if any.
      void
      issue()
      {
        if (line == end)
        {
          if (current + 1 >= n_ranges)
            return;
          ++current;
          line = begins[current];
          end  = ends[current];
        }
        __builtin_prefetch(line, 1, 2);
        line += line_bytes;
      }

      /// Cache lines still queued (for the tests).
      std::size_t
      lines_left() const;

      static constexpr std::size_t line_bytes = 64;

    private:
      static constexpr unsigned int max_ranges         = 20;
      const char                   *begins[max_ranges] = {}, *ends[max_ranges] = {};
      unsigned int                  n_ranges = 0, current = 0;
      const char                   *line = nullptr, *end = nullptr;
    };

    /// This thread's queue: the contact loop consumes it.
    PrefetchQueue &
    thread_prefetch_queue();

    /// Queues @p next to be prefetched during this thread's next DEM step.
    inline void
    prefetch_during_next_step(const RveState &next)
    {
      thread_prefetch_queue().set(next);
    }
  } // namespace dem
} // namespace frost
