#pragma once

#include <frost/dem/ice_bond_law.h>

namespace frost
{
  namespace dem
  {
    /**
     * Material and numerical parameters of an RVE (the paper's Tables 1 and 3, and the
     * conventions doc/paper_notes.md asks to expose).
     */
    struct ContactParameters
    {
      /// Stiffness and strength as functions of ice saturation (Eqs. 48-50).
      IceBondLaw bond_law;
      /// k_t / k_n (Table 1's "Poisson's ratio" nu_c, doc/paper_notes.md).
      double stiffness_ratio = 0.8;
      /// Coulomb friction coefficient mu (Eq. 44).
      double friction = 0.5;
      /// Local non-viscous damping coefficient (Cundall): force reduced by alpha |F| sign(v).
      double local_damping = 0.7;
      /// Out-of-plane thickness t (m): V_RVE = A t in Eq. 53 and grain mass rho pi r^2 t.
      double thickness = 1.0;
      /// Grain density (kg/m^3).
      double grain_density = 2650.0;
      /// Bonds form between grains whose gap is at most this fraction of their harmonic radius.
      double bond_gap_tolerance = 0.05;
      /// Bonds form when S_c reaches this value (and melt when S_c falls to melting_saturation).
      double formation_saturation = 1e-3;
      double melting_saturation   = 0.0;
      /// DEM time step = safety sqrt(m_min / k_max), k_max with the frozen stiffness.
      double time_step_safety = 0.2;
      /// Verlet skin as a fraction of the smallest dry radius.
      double verlet_skin = 0.4;
      /// Fraction f of the ice volume that enlarges the grains in Eq. 45 (1: as printed).
      double ice_volume_factor = 1.0;
    };
  } // namespace dem
} // namespace frost
