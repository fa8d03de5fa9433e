#pragma once

#include <frost/dem/rve.h>

#include <cstdint>
#include <string>

namespace frost
{
  namespace dem
  {
    /// Limits beyond which an RVE counts as failed (doc/coupling.md, "RVE failure").
    struct HealthLimits
    {
      /// Largest ratio of the mean net force on a grain to the mean contact force that still
      /// counts as settling.
      double max_unbalanced_force = 1.0;
      /// Consecutive increments above max_unbalanced_force after which the RVE has failed.
      unsigned int unsettled_increments = 1000;
      /// Bounds of the cell's volume ratio det F (collapse or blow-up of the cell).
      double min_volume_ratio = 0.5, max_volume_ratio = 2.0;
      /// Largest displacement of a grain in one DEM step, as a fraction of its radius: faster
      /// grains jump through their neighbours (they escape the packing).
      double max_step_displacement = 0.5;
    };

    /// What the health check of one increment found.
    enum class Health : std::uint8_t
    {
      ok = 0,
      not_finite,     ///< NaN or infinity in the stress, positions or velocities
      grains_escape,  ///< a grain moves more than max_step_displacement of its radius per step
      cell_collapses, ///< det F out of bounds, or the cell narrower than the contact range
      unsettled       ///< the unbalanced force stayed above its limit for too many increments
    };

    /// A sentence naming the reason, for messages.
    std::string
    describe(Health health, const HealthLimits &limits);

    /**
     * Checks an RVE after an increment whose result is @p result. @p unsettled counts the
     * consecutive unsettled increments before this one and is updated. The check loops once over
     * the grains (not over contacts) and allocates nothing.
     */
    Health
    check_health(const Rve          &rve,
                 const RveResult    &result,
                 const HealthLimits &limits,
                 std::uint32_t      &unsettled);
  } // namespace dem
} // namespace frost
