#pragma once

#include <frost/dem/contact_force.h>
#include <frost/dem/neighbor_search.h>
#include <frost/dem/rve_state.h>

#include <array>

namespace frost
{
  namespace dem
  {
    /// How one macroscale increment is applied to the RVE (doc/paper_notes.md: the main
    /// speed-accuracy knob of the method).
    struct IncrementControl
    {
      unsigned int steps            = 1; ///< DEM steps the increment is spread over evenly
      unsigned int relaxation_steps = 0; ///< further steps at a fixed cell
    };

    /// What an RVE returns after an increment.
    struct RveResult
    {
      Mat2          stress;                ///< homogenised Cauchy stress (Pa, tension +; Eq. 53)
      double        mean_stress       = 0; ///< sigma_v (Eq. 54)
      double        deviatoric_stress = 0; ///< sigma_d (Eq. 55)
      unsigned int  n_contacts        = 0; ///< pairs carrying force (touching or bonded)
      unsigned int  n_bonds           = 0; ///< intact bonds
      double        coordination      = 0; ///< 2 n_contacts / n_grains
      double        max_overlap       = 0; ///< largest overlap / harmonic radius
      double        porosity          = 0; ///< 1 - grain area / cell area (dry grains)
      double        unbalanced_force  = 0; ///< mean |net force| / mean |contact force|
      BondCounters  bonds;                 ///< cumulative bond events
      std::uint64_t n_steps = 0;           ///< DEM steps done so far
    };

    /**
     * A periodic RVE of ice-bonded discs (paper Sec. 4), driven by a displacement-gradient
     * increment per macroscale step.
     */
    class Rve
    {
    public:
      explicit Rve(RveState state);

      /**
       * Applies the displacement-gradient increment @p grad_u (Eq. 51, thermal part included by the
       * caller) at ice saturation @p S_c: the cell follows F^{k+1} = (I + L dt) F^k (Eq. 52) with
       * L = grad_u / (steps dt) over control.steps DEM steps, then control.relaxation_steps steps
       * at a fixed cell. S_c moves linearly from its previous value over the steps; the grain radii
       * follow Eq. 45; bonds form (or melt) as S_c requires.
       */
      RveResult
      apply(const Mat2 &grad_u, double S_c, const IncrementControl &control = {});

      /// One DEM step with the velocity gradient L (1/s): the grains and the cell move with the
      /// forces of the current configuration, then the forces are evaluated where they arrived.
      void
      step(const Mat2 &L);

      /// Stress and diagnostics of the current configuration, i.e. at the end of the last DEM step
      /// (gathered in its force loop: the call costs nothing per grain or contact); porosity and
      /// bond counters are those of now.
      RveResult
      result() const;

      /// Homogenised stress of the last step (Pa, tension positive, Eq. 53).
      Mat2
      stress() const;

      /// F = H H_0^-1, the deformation of the cell since the prepared packing.
      Mat2
      deformation_gradient() const
      {
        return s.cell * s.reference_cell.inverse();
      }

      double
      time_step() const
      {
        return s.time_step;
      }

      const RveState &
      state() const
      {
        return s;
      }

      /// The contact law at the current S_c.
      const ContactLaw &
      contact_law() const
      {
        return law;
      }

      /// Changes parameters (e.g. friction after compaction); the time step is recomputed.
      void
      set_parameters(const ContactParameters &parameters);

      /// DEM time step for these grains and parameters (stiffest, frozen state).
      static double
      stable_time_step(const RveState &state);

      /// Sets S_c at once (radii, stiffness, bonds), without deforming the cell.
      void
      set_ice_saturation(double S_c);

    private:
      /// Kick and drift of one DEM step with the forces of the current configuration (evaluated
      /// first if a change of radii or law made them stale).
      void
      advance(const Mat2 &L);
      /// Contact forces and Love-Weber stress at the current configuration; the tangential
      /// springs advance by the relative motion over @p tangential_dt.
      void
      evaluate_forces(double tangential_dt);
      /// Forces of the unmoved configuration after its radii or law changed.
      void
      refresh_forces();
      void
      update_radii(double S_c);
      double
      largest_radius() const;
      void
      update_time_step();
      void
      form_or_melt_bonds(double S_c);

      RveState       s;
      NeighborSearch search;
      ContactLaw     law;
      double         grain_area = 0; ///< sum of pi r_0^2 (the dry grains do not change)
      /// The largest current radius, kept with the radii (they change only in update_radii):
      /// apply() asks for it at every call, and a scan of the grains cost 3% of a coupled step.
      double r_max = 0;
      /// The largest 1 / m of the grains, for the time step (it changes only in set_parameters).
      double max_inv_mass = 0;
    };

    /**
     * The secant stiffness of @p state within one increment of @p strain spread as @p increment
     * says, at ice saturation @p S_c, measured on copies: column c is the stress response (xx,
     * yy, symmetric xy) to a compression along x (c = 0), along y (1) or a symmetric shear (2),
     * minus the drift under a zero increment (a packing is in equilibrium only to a tolerance),
     * over the strain.
     */
    std::array<std::array<double, 3>, 3>
    secant_stiffness(const RveState         &state,
                     double                  S_c,
                     double                  strain,
                     const IncrementControl &increment);

    /**
     * The secant shear stiffness 2G of @p state at the shear strain @p gamma and ice saturation
     * @p S_c: the mean of its response to pure shear (eps_yy = -eps_xx = gamma, Delta (sigma_yy -
     * sigma_xx) / 2) and to simple shear (eps_xy = gamma, Delta sigma_xy), each over gamma, minus
     * the drift of an idle copy, the strain spread as @p increment says (on fresh copies). Pure
     * shear is applied as such: at strains where the packing softens, the columns of
     * secant_stiffness() do not add up to it.
     */
    double
    shear_secant(const RveState         &state,
                 double                  S_c,
                 double                  gamma,
                 const IncrementControl &increment);
  } // namespace dem
} // namespace frost
