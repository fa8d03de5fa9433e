#pragma once

#include <frost/dem/contact_parameters.h>
#include <frost/dem/packing.h>
#include <frost/dem/rve.h>
#include <frost/dem/rve_health.h>

#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  namespace physics
  {
    /**
     * Subsection "DEM RVE": the RVE attached to material points (and to the RVE laboratory
     * scene): contact and bond law, packing preparation, and how a macroscale increment is applied.
     * Defaults are the paper's Tables 1 and 3 (medium bond) with the calibrated 2D convention of
     * doc/dem.md.
     */
    /**
     * Subsection "DEM RVE/Where needed": when a point of the model 'DEM RVE where needed' leaves
     * its continuum law for a DEM RVE of its own (issue 18, doc/coupling.md). A point is promoted
     * when any listed criterion fires at it, or at a point within the neighbourhood distance; it
     * keeps its RVE from then on.
     */
    struct PromotionParameters
    {
      enum class Criterion
      {
        temperature,    ///< T below the freezing point (0 C) plus the band
        ice_saturation, ///< S_c above the threshold
        strain,         ///< the norm of the accumulated strain above the threshold
        stress_ratio,   ///< q / p above the threshold (or p <= 0)
        region          ///< the region expression nonzero at the point
      };
      std::vector<Criterion> criteria         = {Criterion::ice_saturation};
      double                 temperature_band = 0.5;
      double                 ice_saturation   = 0.01;
      double                 strain           = 1e-3;
      double                 stress_ratio     = 0.5;
      std::string            region           = "0";
      double                 neighbourhood    = 0.5;
      double                 drive_strain     = 1e-5;
      unsigned int           relaxation_steps = 100;
      unsigned int           tangent_steps    = 100;
      /// The shear strain at which the continuum law's softening is measured (0: no softening).
      double softening_strain = 0;

      bool
      has(const Criterion c) const
      {
        for (const auto k : criteria)
          if (k == c)
            return true;
        return false;
      }

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      /// Parses the subsection; throws frost::InputError for a threshold out of range.
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };


    struct DemRveParameters
    {
      dem::ContactParameters contact;
      dem::PackingParameters packing;
      dem::IncrementControl  increment;
      /// When an RVE at a material point counts as failed (subsection "Failure").
      dem::HealthLimits health;
      /// What a scene does when an RVE fails.
      enum class FailureAction
      {
        stop,            ///< write a checkpoint, name the point, time and reason, and stop
        keep_last_stress ///< the point keeps its last stress, the RVE is no longer run
      } failure_action = FailureAction::stop;
      /// Packings a scene prepares (seeds packing.seed, packing.seed + 1, ...).
      unsigned int n_packings = 1;
      /// Whether the thermal strain of Eq. 51 is scaled to the plane-strain thermal stress.
      bool plane_strain_thermal = false;
      /// Relative stress tolerance of the equilibration an MPM scene applies (0: none).
      double equilibrium_tolerance = 1e-4;
      /// A prepared packing to load instead of preparing one ("" = prepare).
      std::string packing_file;
      /// Where to save the prepared packing ("" = do not save).
      std::string save_packing_file;
      /// When a point of 'DEM RVE where needed' is given its RVE.
      PromotionParameters where_needed;

      /// The files of 'Packing file' (a comma-separated list; empty if none).
      std::vector<std::string>
      packing_files() const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /**
     * Refuses, with a frost::InputError "@p what cannot be used: ...@p where.", a packing whose
     * grains reach across its periodic cell, whose porosity is not above 0 or whose largest
     * overlap exceeds 0.25 of the smaller radius: grains scaled up by another program, or
     * prepared too soft for their target pressure.
     */
    void
    check_packing(const dem::RveState &packing, const std::string &what, const std::string &where);

    /**
     * Loads the packing file of @p parameters (and check_packing()s it). A missing or corrupted
     * file, or a packing prepared with another out-of-plane thickness or grain density than @p
     * parameters give (its stresses would not hold), is refused with a frost::InputError naming the
     * entry.
     */
    dem::RveState
    load_packing(const DemRveParameters &parameters, const std::string &file);

    /// The one packing file of @p parameters (the RVE laboratory); refuses a list.
    dem::RveState
    load_packing(const DemRveParameters &parameters);
  } // namespace physics
} // namespace frost
