#pragma once

#include <frost/dem/rve_state.h>

#include <array>
#include <vector>

namespace frost
{
  namespace dem
  {
    /// Number of per-grain arrays of an RVE state: the grains' 13 and the Verlet list's 3.
    inline constexpr unsigned int n_state_arrays = 16;

    /**
     * The per-grain arrays of @p state, in the order a DEM step reads them (the leapfrog's, the
     * radii, the skin check's): one list for what walks a state's memory (the prefetch queue,
     * the pool's memory report).
     */
    std::array<const std::vector<double> *, n_state_arrays>
    state_arrays(const RveState &state);
  } // namespace dem
} // namespace frost
