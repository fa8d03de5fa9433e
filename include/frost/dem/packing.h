#pragma once

#include <frost/dem/rve_state.h>

#include <cstdint>
#include <ostream>

namespace frost
{
  namespace dem
  {
    /// How a packing is generated and compacted.
    struct PackingParameters
    {
      unsigned int  n_grains               = 400;
      double        r_min                  = 3e-3; ///< m
      double        r_max                  = 7e-3; ///< m
      std::uint64_t seed                   = 1;
      double        initial_solid_fraction = 0.4; ///< of the random gas the compaction starts from
      double        target_pressure        = 1e5; ///< mean compressive stress to reach (Pa)
      double compaction_friction  = 0.08; ///< friction during compaction (calibrated: doc/dem.md)
      double max_strain_per_step  = 2e-5; ///< servo limit on |L dt|
      double pressure_tolerance   = 0.01; ///< relative
      double unbalanced_tolerance = 0.01;
      unsigned long max_steps     = 2000000;
    };

    /// Dry grains with radii uniform in [r_min, r_max], placed without overlap at random in a
    /// square periodic cell (seeded, reproducible on every platform).
    RveState
    generate_random_packing(const PackingParameters &packing, const ContactParameters &contact);

    /**
     * Isotropic servo-controlled compaction of @p state to the target pressure, first with the
     * compaction friction, then with the state's own friction, until pressure and unbalanced force
     * are within tolerance. Sets the reference cell and initial porosity of the prepared packing.
     * Progress goes to @p log (if not null). Returns the number of DEM steps taken.
     */
    unsigned long
    compact_isotropically(RveState &state, const PackingParameters &packing, std::ostream *log);

    /**
     * Servo-controls the cell of a prepared packing until its stress is the isotropic
     * -@p pressure (tension positive) in every component to @p tolerance * pressure, with a
     * settled unbalanced force: the packing then balances a surcharge of @p pressure exactly, so
     * that a scene whose points start from it starts in equilibrium. The prepared state becomes
     * the reference (cell, porosity). @p modulus is an estimate of the constrained modulus (it
     * sets the gain). Returns the DEM steps taken; throws if it does not settle in @p max_steps.
     */
    unsigned long
    equilibrate_isotropically(RveState     &state,
                              double        pressure,
                              double        tolerance,
                              double        modulus,
                              unsigned long max_steps = 400000);
  } // namespace dem
} // namespace frost
