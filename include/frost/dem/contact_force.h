#pragma once

#include <frost/dem/rve_state.h>

namespace frost
{
  namespace dem
  {
    /**
     * The contact law of one DEM step, with the ice-dependent values already evaluated for the
     * RVE's current S_c (all pairs of an RVE share one S_c).
     */
    struct ContactLaw
    {
      double youngs_modulus;  ///< E_c(S_c): k_n = E_c r_harmonic (Eqs. 42, 49)
      double stiffness_ratio; ///< k_t / k_n
      double friction;        ///< mu (Eq. 44)
      double normal_strength; ///< C_n(S_c) (Eqs. 46, 48)
      double shear_strength;  ///< C_t(S_c) (Eqs. 47, 48)

      static ContactLaw
      at_saturation(const ContactParameters &p, double S_c);
    };

    /**
     * Computes contact and bond forces of all pairs and accumulates them into grains.fx, fy and
     * torque (which must be zeroed before), the Love-Weber sum (Eq. 53) into state.stress (not yet
     * divided by the volume) and the bond events into @p events.
     *
     * Frictional contact: f_n = k_n overlap, incremental tangential spring k_t, Coulomb cap
     * (Eqs. 42-44). Bonded contact: the normal spring also carries tension; the bond breaks when
     * the tension exceeds C_n min(r_i, r_j)^2 or |f_t| exceeds mu max(f_n, 0) + C_t min(r_i, r_j)^2
     * (Eqs. 46-47, compression positive in the friction term). A bond broken in tension loses the
     * contact, one broken in shear becomes frictional.
     *
     * @p velocity_gradient is the L that moved the cell over the last step: with the grains'
     * fluctuating velocities it gives the relative motion that produced the current overlaps, and
     * its part L d enters the tangential increment.
     */
    void
    compute_contact_forces(RveState         &state,
                           const ContactLaw &law,
                           const Mat2       &velocity_gradient,
                           double            dt,
                           BondCounters     &events);
  } // namespace dem
} // namespace frost
