#include <frost/dem/contact_force.h>

#include <algorithm>
#include <cmath>

namespace frost
{
  namespace dem
  {
    ContactLaw
    ContactLaw::at_saturation(const ContactParameters &p, const double S_c)
    {
      return {p.bond_law.youngs_modulus(S_c),
              p.stiffness_ratio,
              p.friction,
              p.bond_law.normal_strength(S_c),
              p.bond_law.tangential_strength(S_c)};
    }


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
      const double *__restrict sx = g.sx.data(), *__restrict sy = g.sy.data();
      const double *__restrict vx = g.vx.data(), *__restrict vy = g.vy.data();
      const double *__restrict om = g.omega.data(), *__restrict r = g.r.data();
      double *__restrict fx = g.fx.data(), *__restrict fy = g.fy.data();
      double *__restrict tq = g.torque.data();

      const Mat2    H = state.cell;
      const double  E = law.youngs_modulus, kt_ratio = law.stiffness_ratio, mu = law.friction;
      const double  Cn = law.normal_strength, Ct = law.shear_strength;
      double        s_xx = 0, s_xy = 0, s_yx = 0, s_yy = 0, sum_f = 0, max_overlap = 0;
      std::uint32_t n_contacts = 0, n_bonds = 0;

      for (Pair &p : state.pairs)
      {
        const unsigned int i = p.i, j = p.j;
        const double       dsx = sx[j] - sx[i] + p.image_x, dsy = sy[j] - sy[i] + p.image_y;
        const double       dx = H.xx * dsx + H.xy * dsy, dy = H.yx * dsx + H.yy * dsy;
        const double       dist2 = dx * dx + dy * dy;
        const double       ri = r[i], rj = r[j], R = ri + rj;
        const bool         bonded = p.flags & pair_bonded;
        if (!bonded && dist2 >= R * R)
        {
          p.ft = 0; // out of contact: the tangential spring is released
          continue;
        }
        const double dist = std::sqrt(dist2), inv = 1.0 / dist;
        const double nx = dx * inv, ny = dy * inv, tx = -ny, ty = nx;
        const double overlap = R - dist + (bonded ? p.gap0 : 0.0);
        const double r_harm  = 2 * ri * rj / R;
        const double kn = E * r_harm, kt = kt_ratio * kn;
        double       fn = kn * overlap; // compression positive

        // Relative velocity of j's contact point with respect to i's, homogeneous part L d.
        const double rvx = vx[j] - vx[i] + L.xx * dx + L.xy * dy;
        const double rvy = vy[j] - vy[i] + L.yx * dx + L.yy * dy;
        const double vt  = rvx * tx + rvy * ty - om[i] * ri - om[j] * rj;
        double       ft  = p.ft - kt * vt * dt;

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
      state.stress            = {s_xx, s_xy, s_yx, s_yy};
      state.sum_contact_force = sum_f;
      state.max_overlap       = max_overlap;
      state.n_contacts        = n_contacts;
      state.n_bonds           = n_bonds;
    }
  } // namespace dem
} // namespace frost
