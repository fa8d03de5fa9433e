#include <frost/dem/contact_force.h>
#include <frost/dem/prefetch.h>
#include <frost/dem/vectorisation.h>

#include <algorithm>
#include <cmath>
#include <vector>

#if defined(__SSE2__)
#  include <emmintrin.h>
#endif

namespace frost
{
  namespace dem
  {
    ContactLaw
    ContactLaw::at_saturation(const ContactParameters &p, const double S_c)
    {
      // One Phi(S_c) for the three (Eqs. 48-50): an RVE with ice takes its law anew at every DEM
      // step, and Phi's two powers were 2% of a coupled step three times over.
      const IceBondLaw &b   = p.bond_law;
      const double      phi = b.phi(S_c);
      return {b.youngs_modulus_at_phi(phi),
              p.stiffness_ratio,
              p.friction,
              b.normal_strength_at_phi(phi),
              b.tangential_strength_at_phi(phi)};
    }


    namespace
    {
      /**
       * What the contact law needs of every pair before its branches: the branch vector d, |d|^2,
       * |d|, 1 / |d|, the harmonic radius and the relative tangential velocity. One
       * array per quantity, filled by a loop without branches or writes to the grains, which
       * does two pairs at a time where SSE2 is there. Each lane does the operations of the
       * scalar expression in its order and SSE2 rounds as scalar arithmetic does, so the
       * values, and the forces made from them, are bitwise those of one loop over the pairs:
       * every finite one (a NaN, of coincident grains, may carry the other sign, which IEEE
       * leaves open; such an RVE fails its health check either way).
       */
      struct PairGeometry
      {
        std::vector<double> storage;
        double             *dx, *dy, *dist2, *dist, *inv, *r_harm, *vt;

        void
        reserve(const std::size_t n)
        {
          if (storage.size() < 7 * n)
            storage.resize(7 * n);
          dx     = storage.data();
          dy     = dx + n;
          dist2  = dy + n;
          dist   = dist2 + n;
          inv    = dist + n;
          r_harm = inv + n;
          vt     = r_harm + n;
        }
      };


      /// One set per thread: an RVE's pass over its pairs overwrites it before reading it.
      PairGeometry &
      pair_geometry()
      {
        static thread_local PairGeometry g;
        return g;
      }


      void
      compute_pair_geometry(const RveState &state, const Mat2 &L, PairGeometry &w)
      {
        const Grains &g             = state.grains;
        const double *__restrict sx = g.sx.data(), *__restrict sy = g.sy.data();
        const double *__restrict vx = g.vx.data(), *__restrict vy = g.vy.data();
        const double *__restrict om = g.omega.data(), *__restrict r = g.r.data();
        const Pair *__restrict pairs = state.pairs.data();
        const Mat2        H          = state.cell;
        const std::size_t n          = state.pairs.size();
        double *__restrict w_dx = w.dx, *__restrict w_dy = w.dy, *__restrict w_d2 = w.dist2;
        double *__restrict w_dist = w.dist, *__restrict w_inv = w.inv;
        double *__restrict w_rh = w.r_harm, *__restrict w_vt = w.vt;
        std::size_t k = 0;
#if defined(__SSE2__)
        const __m128d Hxx = _mm_set1_pd(H.xx), Hxy = _mm_set1_pd(H.xy);
        const __m128d Hyx = _mm_set1_pd(H.yx), Hyy = _mm_set1_pd(H.yy);
        const __m128d Lxx = _mm_set1_pd(L.xx), Lxy = _mm_set1_pd(L.xy);
        const __m128d Lyx = _mm_set1_pd(L.yx), Lyy = _mm_set1_pd(L.yy);
        const __m128d one = _mm_set1_pd(1.0), two = _mm_set1_pd(2.0), sign = _mm_set1_pd(-0.0);
        for (const std::size_t n_vector = vectorised_loops() ? n : 0; k + 1 < n_vector; k += 2)
        {
          const Pair &a = pairs[k], &b = pairs[k + 1];
          // Lane 0 is pair k, lane 1 pair k + 1.
          auto of_i = [&](const double *__restrict v) { return _mm_set_pd(v[b.i], v[a.i]); };
          auto of_j = [&](const double *__restrict v) { return _mm_set_pd(v[b.j], v[a.j]); };
          const __m128d dsx =
              _mm_add_pd(_mm_sub_pd(of_j(sx), of_i(sx)), _mm_set_pd(b.image_x, a.image_x));
          const __m128d dsy =
              _mm_add_pd(_mm_sub_pd(of_j(sy), of_i(sy)), _mm_set_pd(b.image_y, a.image_y));
          const __m128d dx = _mm_add_pd(_mm_mul_pd(Hxx, dsx), _mm_mul_pd(Hxy, dsy));
          const __m128d dy = _mm_add_pd(_mm_mul_pd(Hyx, dsx), _mm_mul_pd(Hyy, dsy));
          const __m128d d2 = _mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy));
          const __m128d ri = of_i(r), rj = of_j(r);
          const __m128d R    = _mm_add_pd(ri, rj);
          const __m128d dist = _mm_sqrt_pd(d2), inv = _mm_div_pd(one, dist);
          const __m128d nx = _mm_mul_pd(dx, inv), ny = _mm_mul_pd(dy, inv);
          const __m128d tx = _mm_xor_pd(ny, sign); // t = (-n_y, n_x), negated exactly
          const __m128d rvx =
              _mm_add_pd(_mm_add_pd(_mm_sub_pd(of_j(vx), of_i(vx)), _mm_mul_pd(Lxx, dx)),
                         _mm_mul_pd(Lxy, dy));
          const __m128d rvy =
              _mm_add_pd(_mm_add_pd(_mm_sub_pd(of_j(vy), of_i(vy)), _mm_mul_pd(Lyx, dx)),
                         _mm_mul_pd(Lyy, dy));
          __m128d vt = _mm_add_pd(_mm_mul_pd(rvx, tx), _mm_mul_pd(rvy, nx));
          vt         = _mm_sub_pd(vt, _mm_mul_pd(of_i(om), ri));
          vt         = _mm_sub_pd(vt, _mm_mul_pd(of_j(om), rj));
          _mm_storeu_pd(w_dx + k, dx);
          _mm_storeu_pd(w_dy + k, dy);
          _mm_storeu_pd(w_d2 + k, d2);
          _mm_storeu_pd(w_dist + k, dist);
          _mm_storeu_pd(w_inv + k, inv);
          _mm_storeu_pd(w_rh + k, _mm_div_pd(_mm_mul_pd(_mm_mul_pd(two, ri), rj), R));
          _mm_storeu_pd(w_vt + k, vt);
        }
#endif
        for (; k < n; ++k)
        {
          const Pair        &p = pairs[k];
          const unsigned int i = p.i, j = p.j;
          const double       dsx = sx[j] - sx[i] + p.image_x, dsy = sy[j] - sy[i] + p.image_y;
          const double       dx = H.xx * dsx + H.xy * dsy, dy = H.yx * dsx + H.yy * dsy;
          const double       dist2 = dx * dx + dy * dy;
          const double       ri = r[i], rj = r[j], R = ri + rj;
          const double       dist = std::sqrt(dist2), inv = 1.0 / dist;
          const double       nx = dx * inv, ny = dy * inv, tx = -ny, ty = nx;
          const double       rvx = vx[j] - vx[i] + L.xx * dx + L.xy * dy;
          const double       rvy = vy[j] - vy[i] + L.yx * dx + L.yy * dy;
          w_dx[k]                = dx;
          w_dy[k]                = dy;
          w_d2[k]                = dist2;
          w_dist[k]              = dist;
          w_inv[k]               = inv;
          w_rh[k]                = 2 * ri * rj / R;
          w_vt[k]                = rvx * tx + rvy * ty - om[i] * ri - om[j] * rj;
        }
      }
    } // namespace


    void
    compute_contact_forces(RveState         &state,
                           const ContactLaw &law,
                           const Mat2       &L,
                           const double      dt,
                           BondCounters     &events)
    {
      Grains &g = state.grains;
      // Raw pointers: the loop below is the hot spot of Frost and must not go through bounds or
      // aliasing checks of std::vector.
      const double *__restrict r = g.r.data();
      double *__restrict fx = g.fx.data(), *__restrict fy = g.fy.data();
      double *__restrict tq = g.torque.data();

      PairGeometry &w = pair_geometry();
      w.reserve(state.pairs.size());
      compute_pair_geometry(state, L, w);

      const double  E = law.youngs_modulus, kt_ratio = law.stiffness_ratio, mu = law.friction;
      const double  Cn = law.normal_strength, Ct = law.shear_strength;
      double        s_xx = 0, s_xy = 0, s_yx = 0, s_yy = 0, sum_f = 0, max_overlap = 0;
      std::uint32_t n_contacts = 0, n_bonds = 0;

      // The next RVE's state, two cache lines per pair (prefetch.h). A state has about 1.3 lines
      // per pair at 2.5 pairs per grain; with fewer pairs the rest comes when it is read.
      PrefetchQueue &next = thread_prefetch_queue();

      const std::size_t n_pairs = state.pairs.size();
      Pair *__restrict pairs    = state.pairs.data();
      for (std::size_t k = 0; k < n_pairs; ++k)
      {
        next.issue();
        next.issue();
        Pair              &p = pairs[k];
        const unsigned int i = p.i, j = p.j;
        const double       ri = r[i], rj = r[j], R = ri + rj;
        const bool         bonded = p.flags & pair_bonded;
        if (!bonded && w.dist2[k] >= R * R)
        {
          p.ft = 0; // out of contact: the tangential spring is released
          continue;
        }
        const double dx = w.dx[k], dy = w.dy[k], dist = w.dist[k], inv = w.inv[k];
        const double nx = dx * inv, ny = dy * inv, tx = -ny, ty = nx;
        const double overlap = R - dist + (bonded ? p.gap0 : 0.0);
        const double r_harm  = w.r_harm[k];
        const double kn = E * r_harm, kt = kt_ratio * kn;
        double       fn = kn * overlap; // compression positive
        double       ft = p.ft - kt * w.vt[k] * dt;

        if (bonded)
        {
          const double rmin2 = std::min(ri, rj) * std::min(ri, rj);
          if (-fn > Cn * rmin2)
          {
            p.flags = (p.flags & ~pair_bonded) | pair_broken;
            ++events.broken_tension;
            p.ft = 0;
            continue; // tension: the contact is lost
          }
          if (std::abs(ft) > mu * std::max(fn, 0.0) + Ct * rmin2)
          {
            p.flags = (p.flags & ~pair_bonded) | pair_broken;
            ++events.broken_shear;
            fn = kn * (R - dist); // frictional from now on: the bond's stretch no longer counts
            if (fn <= 0)
            {
              p.ft = 0;
              continue;
            }
            const double cap = mu * fn;
            ft               = std::clamp(ft, -cap, cap);
          }
        }
        else
        {
          const double cap = mu * fn;
          ft               = std::clamp(ft, -cap, cap);
        }
        p.ft = ft;
        ++n_contacts;
        n_bonds += (p.flags & pair_bonded) ? 1 : 0;
        max_overlap = std::max(max_overlap, overlap / r_harm);

        // Force on j (on i the opposite), torques about the grain centres.
        const double Fx = fn * nx + ft * tx, Fy = fn * ny + ft * ty;
        fx[j] += Fx;
        fy[j] += Fy;
        fx[i] -= Fx;
        fy[i] -= Fy;
        tq[i] -= ri * ft;
        tq[j] -= rj * ft;

        // Love-Weber: branch vector i -> j times the force on i from j (tension positive).
        s_xx -= dx * Fx;
        s_xy -= dx * Fy;
        s_yx -= dy * Fx;
        s_yy -= dy * Fy;
        sum_f += std::sqrt(Fx * Fx + Fy * Fy);
      }
      next.clear();
      state.stress            = {s_xx, s_xy, s_yx, s_yy};
      state.sum_contact_force = sum_f;
      state.max_overlap       = max_overlap;
      state.n_contacts        = n_contacts;
      state.n_bonds           = n_bonds;
    }
  } // namespace dem
} // namespace frost
