#include <frost/dem/neighbor_search.h>
#include <frost/dem/vectorisation.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#if defined(__SSE2__)
#  include <emmintrin.h>
#endif

namespace frost
{
  namespace dem
  {
    NeighborSearch::Scratch &
    NeighborSearch::scratch()
    {
      static thread_local Scratch s;
      return s;
    }


    void
    NeighborSearch::rebuild(RveState &state)
    {
      Scratch          &w         = scratch();
      auto             &bin_start = w.bin_start;
      auto             &bin_of    = w.bin_of;
      auto             &sorted    = w.sorted;
      auto             &next      = w.next;
      auto             &wrap_x    = w.wrap_x;
      auto             &wrap_y    = w.wrap_y;
      auto             &kept      = w.kept;
      auto             &new_pairs = w.new_pairs;
      Grains           &g         = state.grains;
      const std::size_t n         = g.size();
      const Mat2       &H         = state.cell;

      double r_max = 0, r_min = 1e300;
      for (std::size_t k = 0; k < n; ++k)
      {
        r_max = std::max(r_max, g.r[k]);
        r_min = std::min(r_min, g.r[k]);
      }
      // Wrap into [0, 1); remember by how many cells, to shift the images of kept pairs.
      wrap_x.resize(n);
      wrap_y.resize(n);
      for (std::size_t k = 0; k < n; ++k)
      {
        const double fx = std::floor(g.sx[k]), fy = std::floor(g.sy[k]);
        wrap_x[k] = static_cast<int>(fx);
        wrap_y[k] = static_cast<int>(fy);
        g.sx[k] -= fx;
        g.sy[k] -= fy;
      }
      const double skin  = state.parameters.verlet_skin * r_min;
      const double range = 2 * r_max + skin;

      // Widths of the cell normal to its faces: area / length of the other cell vector.
      const double area    = std::abs(H.determinant());
      const double width_a = area / std::hypot(H.xy, H.yy); // normal to the faces s_x = const
      const double width_b = area / std::hypot(H.xx, H.yx);
      if (width_a < 2 * range || width_b < 2 * range)
        throw std::runtime_error("RVE cell too small or too distorted: its width normal to a face "
                                 "is less than twice the interaction range (" +
                                 std::to_string(std::min(width_a, width_b)) + " m vs " +
                                 std::to_string(2 * range) + " m)");
      // Fewer than three bins in a direction gain nothing: use one bin and try all three images.
      const int na = width_a / range >= 3 ? static_cast<int>(width_a / range) : 1;
      const int nb = width_b / range >= 3 ? static_cast<int>(width_b / range) : 1;

      // Counting sort of the grains into bins.
      const unsigned int n_bins = na * nb;
      bin_start.assign(n_bins + 1, 0);
      bin_of.resize(n);
      sorted.resize(n);
      for (std::size_t k = 0; k < n; ++k)
      {
        const int a = std::min(na - 1, static_cast<int>(g.sx[k] * na));
        const int b = std::min(nb - 1, static_cast<int>(g.sy[k] * nb));
        bin_of[k]   = a + na * b;
        ++bin_start[bin_of[k] + 1];
      }
      for (unsigned int b = 0; b < n_bins; ++b)
        bin_start[b + 1] += bin_start[b];
      next.assign(bin_start.begin(), bin_start.end() - 1);
      for (std::size_t k = 0; k < n; ++k)
        sorted[next[bin_of[k]]++] = k;

      new_pairs.clear();
      const int d_a = na == 1 ? 0 : 1, d_b = nb == 1 ? 0 : 1;
      for (std::size_t i = 0; i < n; ++i)
      {
        const int    ai = bin_of[i] % na, bi = bin_of[i] / na;
        const double sxi = g.sx[i], syi = g.sy[i], ri = g.r[i];
        for (int db = -d_b; db <= d_b; ++db)
          for (int da = -d_a; da <= d_a; ++da)
          {
            int       a = ai + da, b = bi + db;
            const int wrap_a = a < 0 ? -1 : (a >= na ? 1 : 0);
            const int wrap_b = b < 0 ? -1 : (b >= nb ? 1 : 0);
            a -= wrap_a * na;
            b -= wrap_b * nb;
            const unsigned int bin = a + na * b;
            for (unsigned int q = bin_start[bin]; q < bin_start[bin + 1]; ++q)
            {
              const unsigned int j = sorted[q];
              if (j <= i)
                continue;
              for (int ia = (na == 1 ? -1 : wrap_a); ia <= (na == 1 ? 1 : wrap_a); ++ia)
                for (int ib = (nb == 1 ? -1 : wrap_b); ib <= (nb == 1 ? 1 : wrap_b); ++ib)
                {
                  const Vec2   d   = H * Vec2{g.sx[j] - sxi + ia, g.sy[j] - syi + ib};
                  const double cut = ri + g.r[j] + skin;
                  if (dot(d, d) < cut * cut)
                    new_pairs.push_back(Pair{static_cast<std::uint32_t>(i),
                                             j,
                                             static_cast<std::int16_t>(ia),
                                             static_cast<std::int16_t>(ib),
                                             0u,
                                             0.0,
                                             0.0});
                }
            }
          }
      }
      // With few bins the same (pair, image) can be found from several bin offsets.
      std::sort(new_pairs.begin(),
                new_pairs.end(),
                [](const Pair &p, const Pair &q)
                {
                  if (p.i != q.i)
                    return p.i < q.i;
                  if (p.j != q.j)
                    return p.j < q.j;
                  if (p.image_x != q.image_x)
                    return p.image_x < q.image_x;
                  return p.image_y < q.image_y;
                });
      new_pairs.erase(std::unique(new_pairs.begin(),
                                  new_pairs.end(),
                                  [](const Pair &p, const Pair &q) {
                                    return p.i == q.i && p.j == q.j && p.image_x == q.image_x &&
                                           p.image_y == q.image_y;
                                  }),
                      new_pairs.end());

      // Carry the contact state over, matching pairs by (i, j) (the cell is wider than twice the
      // range: one image per pair). A pair with a bond, or with a broken bond that may not re-form
      // before the ice melts, is kept even beyond the range, its image shifted by the wrap.
      kept.clear();
      std::size_t q = 0;
      for (const Pair &old : state.pairs)
      {
        while (q < new_pairs.size() &&
               (new_pairs[q].i < old.i || (new_pairs[q].i == old.i && new_pairs[q].j < old.j)))
          ++q;
        if (q < new_pairs.size() && new_pairs[q].i == old.i && new_pairs[q].j == old.j)
        {
          new_pairs[q].ft    = old.ft;
          new_pairs[q].gap0  = old.gap0;
          new_pairs[q].flags = old.flags;
        }
        else if (old.flags != 0)
        {
          Pair            p  = old;
          const long long ix = p.image_x + static_cast<long long>(wrap_x[p.j]) - wrap_x[p.i];
          const long long iy = p.image_y + static_cast<long long>(wrap_y[p.j]) - wrap_y[p.i];
          if (!valid_pair_image(ix) || !valid_pair_image(iy))
            throw std::runtime_error("a bonded pair's grains are more than 32767 cell periods "
                                     "apart");
          p.image_x = static_cast<std::int16_t>(ix);
          p.image_y = static_cast<std::int16_t>(iy);
          kept.push_back(p);
        }
      }
      if (!kept.empty())
      {
        new_pairs.insert(new_pairs.end(), kept.begin(), kept.end());
        std::sort(new_pairs.begin(),
                  new_pairs.end(),
                  [](const Pair &a, const Pair &b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
      }
      // Into the RVE's own buffer, reallocated only when it is too small or more than 1.5 times
      // the list, then with 1/8 of headroom: the lists grow with the ice a little at a time, and
      // neither an allocation at every rebuild nor the thread's buffer of the largest list seen
      // (a swap left each RVE with a capacity of up to twice its list; doc/dem.md).
      const std::size_t n_pairs = new_pairs.size();
      if (state.pairs.capacity() < n_pairs || 2 * state.pairs.capacity() > 3 * n_pairs + 64)
      {
        std::vector<Pair> fitted;
        fitted.reserve(n_pairs + n_pairs / 8 + 8);
        fitted.assign(new_pairs.begin(), new_pairs.end());
        state.pairs.swap(fitted);
      }
      else
        state.pairs.assign(new_pairs.begin(), new_pairs.end());

      state.list_sx   = g.sx;
      state.list_sy   = g.sy;
      state.list_r    = g.r;
      state.list_cell = H;
      state.list_skin = skin;
      ++n_rebuilds;
    }


    bool
    NeighborSearch::needs_rebuild(const RveState &state, const double reserve)
    {
      const Grains &g = state.grains;
      const Mat2   &H = state.cell;
      if (state.list_sx.size() != g.size())
        return true;
      double      max_d2 = 0, max_dr = 0, r_max = 0;
      std::size_t k = 0;
#if defined(__SSE2__)
      // Two grains at a time. _mm_max_pd(v, m) is std::max(m, v) lane by lane (NaN included), and
      // a maximum does not depend on the order it is taken in: the same result as the scalar loop.
      {
        const double *__restrict sx = g.sx.data(), *__restrict sy = g.sy.data();
        const double *__restrict lx = state.list_sx.data(), *__restrict ly = state.list_sy.data();
        const double *__restrict r = g.r.data(), *__restrict lr = state.list_r.data();
        const __m128d Hxx = _mm_set1_pd(H.xx), Hxy = _mm_set1_pd(H.xy);
        const __m128d Hyx = _mm_set1_pd(H.yx), Hyy = _mm_set1_pd(H.yy);
        __m128d       m_d2 = _mm_setzero_pd(), m_dr = _mm_setzero_pd(), m_r = _mm_setzero_pd();
        for (const std::size_t n_vector = vectorised_loops() ? g.size() : 0; k + 1 < n_vector;
             k += 2)
        {
          const __m128d ux = _mm_sub_pd(_mm_loadu_pd(sx + k), _mm_loadu_pd(lx + k));
          const __m128d uy = _mm_sub_pd(_mm_loadu_pd(sy + k), _mm_loadu_pd(ly + k));
          const __m128d dx = _mm_add_pd(_mm_mul_pd(Hxx, ux), _mm_mul_pd(Hxy, uy));
          const __m128d dy = _mm_add_pd(_mm_mul_pd(Hyx, ux), _mm_mul_pd(Hyy, uy));
          const __m128d rk = _mm_loadu_pd(r + k);
          m_d2             = _mm_max_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), m_d2);
          m_dr             = _mm_max_pd(_mm_sub_pd(rk, _mm_loadu_pd(lr + k)), m_dr);
          m_r              = _mm_max_pd(rk, m_r);
        }
        double lanes[2];
        _mm_storeu_pd(lanes, m_d2);
        max_d2 = std::max(lanes[0], lanes[1]);
        _mm_storeu_pd(lanes, m_dr);
        max_dr = std::max(lanes[0], lanes[1]);
        _mm_storeu_pd(lanes, m_r);
        r_max = std::max(lanes[0], lanes[1]);
      }
#endif
      for (; k < g.size(); ++k)
      {
        const Vec2 d = H * Vec2{g.sx[k] - state.list_sx[k], g.sy[k] - state.list_sy[k]};
        max_d2       = std::max(max_d2, dot(d, d));
        max_dr       = std::max(max_dr, g.r[k] - state.list_r[k]);
        r_max        = std::max(r_max, g.r[k]);
      }
      // A pair's distance changes by at most |(H H_list^-1 - I) d| from the cell deformation plus
      // the two fluctuating displacements; radii grow by at most 2 max_dr.
      const double affine = spectral_norm(H * state.list_cell.inverse() - Mat2::identity()) *
                            (2 * r_max + state.list_skin);
      return 2 * std::sqrt(max_d2) + affine + 2 * max_dr > state.list_skin - reserve;
    }
  } // namespace dem
} // namespace frost
