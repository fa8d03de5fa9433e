#include <frost/dem/prefetch.h>
#include <frost/dem/state_arrays.h>

namespace frost
{
  namespace dem
  {
    void
    PrefetchQueue::set(const RveState &next)
    {
      clear();
      issued         = 0;
      const auto add = [this](const void *data, const std::size_t bytes)
      {
        if (bytes == 0)
          return;
        // Whole lines: from the line holding the first byte to the one holding the last.
        const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(data);
        begins[n_ranges]       = a & ~(line_bytes - 1);
        ends[n_ranges]         = ((a + bytes - 1) & ~(line_bytes - 1)) + line_bytes;
        ++n_ranges;
      };
      // The damped leapfrog, the radii, the skin check, then the pairs.
      for (const std::vector<double> *v : state_arrays(next))
        add(v->data(), v->size() * sizeof(double));
      add(next.pairs.data(), next.pairs.size() * sizeof(Pair));
      if (n_ranges > 0)
      {
        line = begins[0];
        end  = ends[0];
      }
    }


    std::size_t
    PrefetchQueue::lines_left() const
    {
      if (n_ranges == 0)
        return 0;
      std::size_t n = (end - line) / line_bytes;
      for (unsigned int k = current + 1; k < n_ranges; ++k)
        n += (ends[k] - begins[k]) / line_bytes;
      return n;
    }


    PrefetchQueue &
    thread_prefetch_queue()
    {
      static thread_local PrefetchQueue queue;
      return queue;
    }
  } // namespace dem
} // namespace frost
