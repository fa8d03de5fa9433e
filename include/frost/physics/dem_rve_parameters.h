#pragma once

#include <frost/dem/contact_parameters.h>
#include <frost/dem/packing.h>
#include <frost/dem/rve.h>

#include <string>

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
    struct DemRveParameters
    {
      dem::ContactParameters contact;
      dem::PackingParameters packing;
      dem::IncrementControl  increment;
      /// A prepared packing to load instead of preparing one ("" = prepare).
      std::string packing_file;
      /// Where to save the prepared packing ("" = do not save).
      std::string save_packing_file;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace physics
} // namespace frost
