#include <frost/dem/vectorisation.h>

#include <atomic>

namespace frost
{
  namespace dem
  {
    namespace
    {
      std::atomic<bool> vectorised{true};
    }


    bool
    vectorised_loops()
    {
      return vectorised.load(std::memory_order_relaxed);
    }


    void
    set_vectorised_loops(const bool on)
    {
      vectorised.store(on, std::memory_order_relaxed);
    }
  } // namespace dem
} // namespace frost
