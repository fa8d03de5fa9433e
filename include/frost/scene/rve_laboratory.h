#pragma once

#include <frost/dem/rve_state.h>
#include <frost/io/output_parameters.h>
#include <frost/physics/dem_rve_parameters.h>

#include <deal.II/base/mpi.h>

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  /**
   * Subsection "RVE laboratory": element tests of one DEM RVE, as a geotechnical laboratory does
   * them on a sample: prepare (or load) a packing, freeze it to an ice saturation under constant
   * confining pressure, then load it (oedometer, biaxial compression at constant confining
   * pressure, or isotropic compression).
   */
  struct RveLaboratoryParameters
  {
    enum class Test
    {
      none,
      oedometer,
      biaxial,
      isotropic
    };
    Test         test                     = Test::oedometer;
    double       ice_saturation           = 0;
    unsigned int freezing_increments      = 100;
    double       confining_pressure       = 1e5;
    bool         constant_volume_freezing = false;
    bool         thaw                     = false;
    double       strain_increment         = 1e-5;
    double       final_strain             = 1e-3;
    unsigned int output_every             = 10;
    bool         snapshots                = true;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);
  };


  /**
   * The "rve laboratory" scene. It runs on one rank (an RVE is a serial object); other ranks wait.
   * Results: OUTPUT/rve_test.csv (one row per output increment), OUTPUT/rve_summary.txt (fitted
   * moduli or peak strength) and grain/contact snapshots for force-chain and rose plots.
   */
  class RveLaboratory
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Parses and checks everything, loads the packing file if one is given (a bad one is an
    /// InputError before anything is written).
    RveLaboratory(dealii::ParameterHandler &prm, MPI_Comm comm);

    void
    run();

  private:
    MPI_Comm                  comm;
    RveLaboratoryParameters   lab;
    physics::DemRveParameters rve_parameters;
    OutputParameters          output_parameters;
    bool                      have_packing = false;
    dem::RveState             loaded_packing;
  };
} // namespace frost
