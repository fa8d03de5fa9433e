#pragma once

#include <cmath>

namespace frost
{
  namespace dem
  {
    /// A 2D vector of frost-dem's own (the library has no deal.II dependency).
    struct Vec2
    {
      double x = 0, y = 0;
    };

    inline Vec2
    operator+(const Vec2 a, const Vec2 b)
    {
      return {a.x + b.x, a.y + b.y};
    }
    inline Vec2
    operator-(const Vec2 a, const Vec2 b)
    {
      return {a.x - b.x, a.y - b.y};
    }
    inline Vec2
    operator*(const double s, const Vec2 a)
    {
      return {s * a.x, s * a.y};
    }
    inline double
    dot(const Vec2 a, const Vec2 b)
    {
      return a.x * b.x + a.y * b.y;
    }
    inline double
    norm(const Vec2 a)
    {
      return std::sqrt(dot(a, a));
    }

    /// A 2x2 matrix, row-major: [[xx, xy], [yx, yy]].
    struct Mat2
    {
      double xx = 0, xy = 0, yx = 0, yy = 0;

      static Mat2
      identity()
      {
        return {1, 0, 0, 1};
      }
      double
      trace() const
      {
        return xx + yy;
      }
      double
      determinant() const
      {
        return xx * yy - xy * yx;
      }
      Mat2
      transpose() const
      {
        return {xx, yx, xy, yy};
      }
      Mat2
      inverse() const
      {
        const double d = 1.0 / determinant();
        return {yy * d, -xy * d, -yx * d, xx * d};
      }
    };

    inline Vec2
    operator*(const Mat2 &m, const Vec2 v)
    {
      return {m.xx * v.x + m.xy * v.y, m.yx * v.x + m.yy * v.y};
    }
    inline Mat2
    operator*(const Mat2 &a, const Mat2 &b)
    {
      return {a.xx * b.xx + a.xy * b.yx,
              a.xx * b.xy + a.xy * b.yy,
              a.yx * b.xx + a.yy * b.yx,
              a.yx * b.xy + a.yy * b.yy};
    }
    inline Mat2
    operator+(const Mat2 &a, const Mat2 &b)
    {
      return {a.xx + b.xx, a.xy + b.xy, a.yx + b.yx, a.yy + b.yy};
    }
    inline Mat2
    operator-(const Mat2 &a, const Mat2 &b)
    {
      return {a.xx - b.xx, a.xy - b.xy, a.yx - b.yx, a.yy - b.yy};
    }
    inline Mat2
    operator*(const double s, const Mat2 &a)
    {
      return {s * a.xx, s * a.xy, s * a.yx, s * a.yy};
    }

    /// Largest singular value (spectral norm) of @p m.
    inline double
    spectral_norm(const Mat2 &m)
    {
      const double a = m.xx * m.xx + m.yx * m.yx, b = m.xx * m.xy + m.yx * m.yy,
                   c          = m.xy * m.xy + m.yy * m.yy;
      const double half_trace = 0.5 * (a + c);
      const double disc       = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
      return std::sqrt(half_trace + disc);
    }

    /// Mean stress sigma_v = tr(sigma) / 2 (Eq. 54).
    inline double
    mean_stress(const Mat2 &s)
    {
      return 0.5 * s.trace();
    }

    /// Deviatoric stress sigma_d = sqrt(s:s / 2), s = sigma - sigma_v I (Eq. 55).
    inline double
    deviatoric_stress(const Mat2 &s)
    {
      const double p = mean_stress(s);
      const double a = s.xx - p, d = s.yy - p;
      return std::sqrt(0.5 * (a * a + d * d + s.xy * s.xy + s.yx * s.yx));
    }

    /// Volumetric strain eps_v = tr(eps) (Eq. 56).
    inline double
    volumetric_strain(const Mat2 &e)
    {
      return e.trace();
    }

    /// Deviatoric strain eps_d = sqrt(2 e:e), e = eps - eps_v I / 2 (Eq. 57).
    inline double
    deviatoric_strain(const Mat2 &e)
    {
      const double h = 0.5 * e.trace();
      const double a = e.xx - h, d = e.yy - h;
      return std::sqrt(2.0 * (a * a + d * d + e.xy * e.xy + e.yx * e.yx));
    }
  } // namespace dem
} // namespace frost
