#include <frost/dem/rve_health.h>
#include <frost/dem/vectorisation.h>

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#  include <emmintrin.h>
#endif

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
      std::size_t     k      = 0;
#if defined(__SSE2__)
      // Two grains at a time, each lane with the scalar loop's operations in its order, and
      // _mm_max_pd(x, m) is std::max(m, x) lane by lane: the same worst value and verdict in a
      // default build (with FROST_NATIVE the compiler may fuse the two loops' multiply-adds
      // differently, as in Rve::advance). A check after every coupled DEM step, it was 3% of the
      // step one grain at a time.
      {
        const double *__restrict vx = g.vx.data(), *__restrict vy = g.vy.data();
        const double *__restrict sx = g.sx.data(), *__restrict sy = g.sy.data();
        const double *__restrict r = g.r.data();
        const __m128d step = _mm_set1_pd(dt), zero = _mm_setzero_pd();
        __m128d       m = zero, ok = _mm_castsi128_pd(_mm_set1_epi32(-1));
        for (const std::size_t n_vector = vectorised_loops() ? g.size() : 0; k + 1 < n_vector;
             k += 2)
        {
          const __m128d v_x = _mm_loadu_pd(vx + k), v_y = _mm_loadu_pd(vy + k);
          const __m128d r_k = _mm_loadu_pd(r + k);
          const __m128d v2  = _mm_add_pd(_mm_mul_pd(v_x, v_x), _mm_mul_pd(v_y, v_y));
          // x is finite exactly when x - x is 0 (inf - inf and NaN - NaN are NaN).
          const __m128d s_x = _mm_loadu_pd(sx + k), s_y = _mm_loadu_pd(sy + k);
          ok = _mm_and_pd(ok, _mm_cmpeq_pd(_mm_sub_pd(v2, v2), zero));
          ok = _mm_and_pd(ok, _mm_cmpeq_pd(_mm_sub_pd(s_x, s_x), zero));
          ok = _mm_and_pd(ok, _mm_cmpeq_pd(_mm_sub_pd(s_y, s_y), zero));
          m  = _mm_max_pd(_mm_div_pd(_mm_mul_pd(_mm_mul_pd(v2, step), step), _mm_mul_pd(r_k, r_k)),
                         m);
        }
        double lanes[2];
        _mm_storeu_pd(lanes, m);
        worst  = std::max(lanes[0], lanes[1]);
        finite = _mm_movemask_pd(ok) == 3;
      }
#endif
      for (; k < g.size(); ++k)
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
