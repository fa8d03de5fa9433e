#include <frost/dem/rve.h>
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
    void
    Grains::resize(const std::size_t n)
    {
      for (auto *v : {&sx,
                      &sy,
                      &vx,
                      &vy,
                      &rotation,
                      &omega,
                      &r0,
                      &r,
                      &inv_mass,
                      &inv_inertia,
                      &fx,
                      &fy,
                      &torque})
        v->resize(n, 0.0);
    }


    namespace
    {
      double
      largest_inverse_mass(const Grains &g)
      {
        double max_inv_m = 0;
        for (std::size_t k = 0; k < g.size(); ++k)
          max_inv_m = std::max(max_inv_m, g.inv_mass[k]);
        return max_inv_m;
      }


      /// The stiffest contact: the frozen modulus at the largest current radius. apply()
      /// recomputes the step when ice has grown the grains beyond that radius.
      double
      time_step_of(const ContactParameters &p, const double max_inv_m, const double r_max)
      {
        const auto  &b     = p.bond_law;
        const double E_max = b.E_c0 + std::max(b.dE_c_max, 0.0);
        return p.time_step_safety * std::sqrt(1.0 / (max_inv_m * E_max * r_max));
      }
    } // namespace


    Rve::Rve(RveState state)
        : s(std::move(state))
    {
      if (s.grains.size() < 2)
        throw std::runtime_error("an RVE needs at least two grains");
      r_max        = *std::max_element(s.grains.r.begin(), s.grains.r.end());
      max_inv_mass = largest_inverse_mass(s.grains);
      if (s.time_step <= 0)
        update_time_step();
      law = ContactLaw::at_saturation(s.parameters, s.ice_saturation);
      for (std::size_t k = 0; k < s.grains.size(); ++k)
        grain_area += M_PI * s.grains.r0[k] * s.grains.r0[k];
      // A state that carries its Verlet list (a loaded state file) keeps it, so that it continues
      // bitwise as the RVE it was saved from.
      if (s.list_sx.size() != s.grains.size())
        search.rebuild(s);
      // A generated packing has no forces yet: evaluate them, so that stress() is that of now.
      if (!s.forces_current)
        refresh_forces();
    }


    double
    Rve::stable_time_step(const RveState &state)
    {
      const Grains &g     = state.grains;
      double        r_max = 0;
      for (std::size_t k = 0; k < g.size(); ++k)
        r_max = std::max(r_max, g.r[k]);
      return time_step_of(state.parameters, largest_inverse_mass(g), r_max);
    }


    double
    Rve::largest_radius() const
    {
      return r_max;
    }


    void
    Rve::update_time_step()
    {
      // stable_time_step(s) without its scan of the grains: the masses change only with the
      // parameters and r_max is kept with the radii. A freezing RVE takes a new step at every
      // call, and the scan was 1% of a coupled step.
      s.time_step        = time_step_of(s.parameters, max_inv_mass, r_max);
      s.time_step_radius = largest_radius();
    }


    void
    Rve::set_parameters(const ContactParameters &parameters)
    {
      s.parameters = parameters;
      // Masses follow the density and the out-of-plane thickness (the same expression as a
      // generated packing's).
      Grains &g = s.grains;
      for (std::size_t k = 0; k < g.size(); ++k)
      {
        const double m = parameters.grain_density * M_PI * g.r0[k] * g.r0[k] * parameters.thickness;
        g.inv_mass[k]  = 1.0 / m;
        g.inv_inertia[k] = 1.0 / (0.5 * m * g.r0[k] * g.r0[k]);
      }
      max_inv_mass = largest_inverse_mass(g);
      update_time_step();
      law = ContactLaw::at_saturation(s.parameters, s.ice_saturation);
      refresh_forces();
    }


    void
    Rve::evaluate_forces(const double tangential_dt)
    {
      Grains &g = s.grains;
      if (NeighborSearch::needs_rebuild(s))
        search.rebuild(s);
      std::fill(g.fx.begin(), g.fx.end(), 0.0);
      std::fill(g.fy.begin(), g.fy.end(), 0.0);
      std::fill(g.torque.begin(), g.torque.end(), 0.0);
      // The relative motion of these forces is the one that brought the grains here: their
      // fluctuating velocities and the last step's homogeneous flow.
      compute_contact_forces(s, law, s.previous_velocity_gradient, tangential_dt, s.bonds);
      s.forces_current = 1;
    }


    void
    Rve::refresh_forces()
    {
      // The grains have not moved since the last evaluation (or never were evaluated): the
      // tangential springs keep their value, only the normal forces and the caps follow the
      // current radii and law.
      evaluate_forces(0.0);
    }


    void
    Rve::advance(const Mat2 &L)
    {
      Grains      &g  = s.grains;
      const auto   n  = g.size();
      const double dt = s.time_step;
      if (!s.forces_current)
        refresh_forces();

      // Leapfrog with local non-viscous damping of the fluctuating motion, in the objective vector
      // form F - alpha |F| v / |v| (the per-component form of Cundall would depend on the frame,
      // and the RVE of a material point rotates).
      const double alpha    = s.parameters.local_damping;
      double *__restrict vx = g.vx.data(), *__restrict vy = g.vy.data();
      double *__restrict om = g.omega.data(), *__restrict rot = g.rotation.data();
      const double *__restrict fx = g.fx.data(), *__restrict fy = g.fy.data();
      const double *__restrict tq = g.torque.data();
      const double *__restrict im = g.inv_mass.data(), *__restrict ii = g.inv_inertia.data();
      double      net = 0; // sum of |net force|, for the unbalanced-force ratio
      std::size_t k   = 0;
#if defined(__SSE2__)
      // Two grains at a time, each lane with the scalar loop's operations in its order (SSE2
      // rounds as scalar arithmetic does), and |F| summed in the grains' order: bitwise the same.
      // Unlike the scalar branch, a grain at rest divides f2 by v2 = 0; the lane is masked out,
      // but the division raises the floating-point flags (nothing in Frost traps them).
      {
        const __m128d a = _mm_set1_pd(alpha), step = _mm_set1_pd(dt), zero = _mm_setzero_pd();
        const __m128d one = _mm_set1_pd(1.0), sign = _mm_set1_pd(-0.0);
        for (const std::size_t n_vector = vectorised_loops() ? n : 0; k + 1 < n_vector; k += 2)
        {
          const __m128d v_x = _mm_loadu_pd(vx + k), v_y = _mm_loadu_pd(vy + k);
          const __m128d f_x = _mm_loadu_pd(fx + k), f_y = _mm_loadu_pd(fy + k);
          const __m128d t = _mm_loadu_pd(tq + k), w = _mm_loadu_pd(om + k);
          const __m128d v2 = _mm_add_pd(_mm_mul_pd(v_x, v_x), _mm_mul_pd(v_y, v_y));
          const __m128d f2 = _mm_add_pd(_mm_mul_pd(f_x, f_x), _mm_mul_pd(f_y, f_y));
          // c = alpha sqrt(f2 / v2) where v2 > 0, else 0 (the masked lanes' NaN is dropped).
          const __m128d c =
              _mm_and_pd(_mm_cmpgt_pd(v2, zero), _mm_mul_pd(a, _mm_sqrt_pd(_mm_div_pd(f2, v2))));
          const __m128d f = _mm_sqrt_pd(f2);
          net += _mm_cvtsd_f64(f);
          net += _mm_cvtsd_f64(_mm_unpackhi_pd(f, f));
          const __m128d ax  = _mm_sub_pd(f_x, _mm_mul_pd(c, v_x));
          const __m128d ay  = _mm_sub_pd(f_y, _mm_mul_pd(c, v_y));
          const __m128d sgn = _mm_sub_pd(_mm_and_pd(_mm_cmpgt_pd(w, zero), one),
                                         _mm_and_pd(_mm_cmplt_pd(w, zero), one));
          const __m128d at  = _mm_sub_pd(t, _mm_mul_pd(_mm_mul_pd(a, _mm_andnot_pd(sign, t)), sgn));
          const __m128d m   = _mm_mul_pd(step, _mm_loadu_pd(im + k));
          _mm_storeu_pd(vx + k, _mm_add_pd(v_x, _mm_mul_pd(m, ax)));
          _mm_storeu_pd(vy + k, _mm_add_pd(v_y, _mm_mul_pd(m, ay)));
          const __m128d w_new =
              _mm_add_pd(w, _mm_mul_pd(_mm_mul_pd(step, _mm_loadu_pd(ii + k)), at));
          _mm_storeu_pd(om + k, w_new);
          _mm_storeu_pd(rot + k, _mm_add_pd(_mm_loadu_pd(rot + k), _mm_mul_pd(step, w_new)));
        }
      }
#endif
      for (; k < n; ++k)
      {
        const double v2 = vx[k] * vx[k] + vy[k] * vy[k];
        const double f2 = fx[k] * fx[k] + fy[k] * fy[k];
        const double c  = v2 > 0 ? alpha * std::sqrt(f2 / v2) : 0.0;
        net += std::sqrt(f2);
        const double ax = fx[k] - c * vx[k];
        const double ay = fy[k] - c * vy[k];
        const double at = tq[k] - alpha * std::abs(tq[k]) * ((om[k] > 0) - (om[k] < 0));
        vx[k] += dt * im[k] * ax;
        vy[k] += dt * im[k] * ay;
        om[k] += dt * ii[k] * at;
        rot[k] += dt * om[k];
      }
      s.sum_net_force = net;

      // Cell: F^{k+1} = (I + L dt) F^k (Eq. 52); grains carried affinely plus their fluctuation.
      s.cell                       = (Mat2::identity() + dt * L) * s.cell;
      s.previous_velocity_gradient = L;
      const Mat2 H_inv             = s.cell.inverse();
      double *__restrict sx = g.sx.data(), *__restrict sy = g.sy.data();
      for (std::size_t k = 0; k < n; ++k)
      {
        sx[k] += dt * (H_inv.xx * vx[k] + H_inv.xy * vy[k]);
        sy[k] += dt * (H_inv.yx * vx[k] + H_inv.yy * vy[k]);
      }
      s.forces_current = 0;
      ++s.n_steps;
    }


    void
    Rve::step(const Mat2 &L)
    {
      advance(L);
      evaluate_forces(s.time_step);
    }


    void
    Rve::update_radii(const double S_c)
    {
      const double eps_v = std::abs(s.cell.determinant() / s.reference_cell.determinant()) - 1.0;
      Grains      &g     = s.grains;
      // Eq. 45's factor is the grains' common one (equivalent_radius_factor): one square root
      // per update, not one per grain, with bitwise the radii of equivalent_radius().
      const double factor =
          equivalent_radius_factor(s.initial_porosity, eps_v, S_c, s.parameters.ice_volume_factor);
      const double *__restrict r0 = g.r0.data();
      double *__restrict r        = g.r.data();
      double r_new                = 0;
      for (std::size_t k = 0; k < g.size(); ++k)
      {
        r[k]  = r0[k] * factor;
        r_new = std::max(r_new, r[k]);
      }
      r_max = r_new;
    }


    void
    Rve::form_or_melt_bonds(const double S_c)
    {
      const ContactParameters &p = s.parameters;
      if (S_c <= p.melting_saturation)
      {
        for (Pair &q : s.pairs)
        {
          if (q.flags & pair_bonded)
            ++s.bonds.melted;
          q.flags = 0;
          q.gap0  = 0;
        }
        return;
      }
      if (S_c < p.formation_saturation)
        return;
      // Every pair within the bond gap tolerance must be in the list.
      if (NeighborSearch::needs_rebuild(s, p.bond_gap_tolerance * largest_radius()))
        search.rebuild(s);
      const Grains &g = s.grains;
      for (Pair &q : s.pairs)
      {
        if (q.flags & (pair_bonded | pair_broken))
          continue;
        const Vec2 d =
            s.cell * Vec2{g.sx[q.j] - g.sx[q.i] + q.image_x, g.sy[q.j] - g.sy[q.i] + q.image_y};
        const double R      = g.r[q.i] + g.r[q.j];
        const double gap    = norm(d) - R;
        const double r_harm = 2 * g.r[q.i] * g.r[q.j] / R;
        if (gap <= p.bond_gap_tolerance * r_harm)
        {
          q.flags |= pair_bonded;
          q.gap0 = std::max(gap, 0.0); // the bond forms free of force
          ++s.bonds.formed;
        }
      }
    }


    void
    Rve::set_ice_saturation(const double S_c)
    {
      s.ice_saturation = std::clamp(S_c, 0.0, 1.0);
      law              = ContactLaw::at_saturation(s.parameters, s.ice_saturation);
      update_radii(s.ice_saturation);
      if (NeighborSearch::needs_rebuild(s))
        search.rebuild(s);
      form_or_melt_bonds(s.ice_saturation);
      refresh_forces();
    }


    RveResult
    Rve::apply(const Mat2 &grad_u, const double S_c_new, const IncrementControl &control)
    {
      const double       S_old = s.ice_saturation;
      const double       S_new = std::clamp(S_c_new, 0.0, 1.0);
      const unsigned int n     = std::max(1u, control.steps);
      if (largest_radius() > s.time_step_radius)
        update_time_step(); // ice has grown the grains: the contacts are stiffer
      const Mat2 L   = (1.0 / (n * s.time_step)) * grad_u;
      const bool ice = S_old > 0 || S_new > 0;

      if (S_new <= s.parameters.melting_saturation && S_old > s.parameters.melting_saturation)
      {
        form_or_melt_bonds(S_new);
        refresh_forces(); // the melted bonds no longer pull
      }
      for (unsigned int k = 0; k < n; ++k)
      {
        advance(L);
        // The forces at the end of the DEM step see the radii and the law of its S_c.
        if (ice)
        {
          s.ice_saturation = k + 1 == n ? S_new : S_old + (S_new - S_old) * (k + 1.0) / n;
          law              = ContactLaw::at_saturation(s.parameters, s.ice_saturation);
          update_radii(s.ice_saturation);
        }
        evaluate_forces(s.time_step);
      }
      s.ice_saturation = S_new;
      if (S_new >= s.parameters.formation_saturation)
        form_or_melt_bonds(S_new);
      for (unsigned int k = 0; k < control.relaxation_steps; ++k)
        step(Mat2{});
      return result();
    }


    Mat2
    Rve::stress() const
    {
      const double volume = std::abs(s.cell.determinant()) * s.parameters.thickness;
      return (1.0 / volume) * s.stress;
    }


    RveResult
    Rve::result() const
    {
      RveResult     res;
      const Grains &g = s.grains;
      res.stress      = stress();
      // Moment balance makes the Love-Weber tensor symmetric at equilibrium; report its
      // symmetric part.
      const double sym = 0.5 * (res.stress.xy + res.stress.yx);
      res.stress.xy = res.stress.yx = sym;
      res.mean_stress               = mean_stress(res.stress);
      res.deviatoric_stress         = deviatoric_stress(res.stress);
      // The diagnostics of the last step, gathered in its force and integration loops.
      res.n_contacts   = s.n_contacts;
      res.n_bonds      = s.n_bonds;
      res.max_overlap  = s.max_overlap;
      res.coordination = 2.0 * res.n_contacts / g.size();
      res.porosity     = 1.0 - grain_area / std::abs(s.cell.determinant());
      res.unbalanced_force =
          res.n_contacts > 0 && s.sum_contact_force > 0
              ? (s.sum_net_force / g.size()) / (s.sum_contact_force / res.n_contacts)
              : 0.0;
      res.bonds   = s.bonds;
      res.n_steps = s.n_steps;
      return res;
    }


    double
    shear_secant(const RveState         &state,
                 const double            S_c,
                 const double            gamma,
                 const IncrementControl &increment)
    {
      Rve          pure(state), simple(state), idle(state);
      const Mat2   a        = pure.apply(Mat2{-gamma, 0, 0, gamma}, S_c, increment).stress;
      const Mat2   b        = simple.apply(Mat2{0, gamma, gamma, 0}, S_c, increment).stress;
      const Mat2   c        = idle.apply(Mat2{}, S_c, increment).stress;
      const double G_pure   = 0.5 * ((a.yy - c.yy) - (a.xx - c.xx)) / gamma;
      const double G_simple = 0.5 * (b.xy + b.yx - c.xy - c.yx) / gamma;
      return 0.5 * (G_pure + G_simple);
    }


    std::array<std::array<double, 3>, 3>
    secant_stiffness(const RveState         &state,
                     const double            S_c,
                     const double            strain,
                     const IncrementControl &increment)
    {
      Rve                                  idle(state);
      const RveResult                      drift         = idle.apply(Mat2{}, S_c, increment);
      const Mat2                           increments[3] = {Mat2{-strain, 0, 0, 0},
                                                            Mat2{0, 0, 0, -strain},
                                                            Mat2{0, strain, strain, 0}};
      const double                         sizes[3]      = {-strain, -strain, strain};
      std::array<std::array<double, 3>, 3> C{};
      for (unsigned int c = 0; c < 3; ++c)
      {
        Rve             loaded(state);
        const RveResult r     = loaded.apply(increments[c], S_c, increment);
        const double    ds[3] = {r.stress.xx - drift.stress.xx,
                                 r.stress.yy - drift.stress.yy,
                                 0.5 * (r.stress.xy + r.stress.yx) -
                                     0.5 * (drift.stress.xy + drift.stress.yx)};
        for (unsigned int k = 0; k < 3; ++k)
          C[k][c] = ds[k] / sizes[c];
      }
      return C;
    }
  } // namespace dem
} // namespace frost
