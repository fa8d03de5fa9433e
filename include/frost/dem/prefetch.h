#pragma once

#include <cstddef>
#include <cstdint>

namespace frost
{
  namespace dem
  {
    struct RveState;

    /**
     * The memory of the RVE a thread steps next, fetched into the caches while it steps the
     * current one. A coupled run steps thousands of RVE states once each in turn, none of them in
     * the caches when its turn comes; the contact loop issues two lines of the queued state per
     * pair, so that the fetches overlap with its arithmetic (doc/dem.md, "Prefetching the next
     * RVE during the pair loop").
     *
     * The queue holds addresses as integers and never reads through them: a prefetch changes no
     * value, and one of memory freed since does no harm. It belongs to one thread and is emptied
     * at the end of the pair loop that consumes it.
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
        line = end = 0;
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
        // A read prefetch into all levels but the first: the line is written by the next step,
        // not this one, and a write prefetch would take it from a core that may still use it.
        __builtin_prefetch(reinterpret_cast<const void *>(line), 0, 2);
        line += line_bytes;
        ++issued;
      }

      /// Cache lines still queued (for the tests).
      std::size_t
      lines_left() const;

      /// Cache lines prefetched since the last set() (for the tests).
      std::size_t
      lines_issued() const
      {
        return issued;
      }

      static constexpr std::uintptr_t line_bytes = 64;

      /// The state's per-grain arrays (state_arrays()) and the pairs.
      static constexpr unsigned int max_ranges = 17;

    private:
      std::uintptr_t begins[max_ranges] = {}, ends[max_ranges] = {};
      unsigned int   n_ranges = 0, current = 0;
      std::uintptr_t line = 0, end = 0;
      std::size_t    issued = 0;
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
