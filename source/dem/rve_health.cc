#include <frost/dem/rve_health.h>

#include <cmath>

namespace frost
{
  namespace dem
  {
    std::string
    describe(const Health health, const HealthLimits &limits)
    {
      switch (health)
      {
        case Health::ok:
          return "healthy";
        case Health::not_finite:
          return "its stress, grain positions or velocities are not finite (NaN or infinity)";
        case Health::grains_escape:
          return "grains escape: a grain moves more than " +
                 std::to_string(limits.max_step_displacement) + " of its radius in one DEM step";
        case Health::cell_collapses:
          return "the periodic cell collapses: its volume ratio det F left [" +
                 std::to_string(limits.min_volume_ratio) + ", " +
                 std::to_string(limits.max_volume_ratio) +
                 "] or it became narrower than the contact range";
        case Health::unsettled:
          return "the unbalanced force stayed above " +
                 std::to_string(limits.max_unbalanced_force) + " of the mean contact force for " +
                 std::to_string(limits.unsettled_increments) + " increments";
      }
      return "unknown";
    }


    Health
    check_health(const Rve          &rve,
                 const RveResult    &result,
                 const HealthLimits &limits,
                 std::uint32_t      &unsettled)
    {
      const Mat2 &s = result.stress;
      if (!std::isfinite(s.xx) || !std::isfinite(s.xy) || !std::isfinite(s.yy) ||
          !std::isfinite(result.unbalanced_force))
        return Health::not_finite;
      const RveState &state  = rve.state();
      const Grains   &g      = state.grains;
      const double    dt     = state.time_step;
      double          worst  = 0; // largest (|v| dt / r)^2
      bool            finite = true;
      for (std::size_t k = 0; k < g.size(); ++k)
      {
        const double v2 = g.vx[k] * g.vx[k] + g.vy[k] * g.vy[k];
        finite &= std::isfinite(v2) && std::isfinite(g.sx[k]) && std::isfinite(g.sy[k]);
        worst = std::max(worst, v2 * dt * dt / (g.r[k] * g.r[k]));
      }
      if (!finite)
        return Health::not_finite;
      if (worst > limits.max_step_displacement * limits.max_step_displacement)
        return Health::grains_escape;
      const double J = std::abs(rve.deformation_gradient().determinant());
      if (!(J >= limits.min_volume_ratio && J <= limits.max_volume_ratio))
        return Health::cell_collapses;
      unsettled = result.unbalanced_force > limits.max_unbalanced_force ? unsettled + 1 : 0;
      if (unsettled >= limits.unsettled_increments)
        return Health::unsettled;
      return Health::ok;
    }
  } // namespace dem
} // namespace frost
