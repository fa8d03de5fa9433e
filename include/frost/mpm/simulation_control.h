#pragma once

namespace dealii
{
  class ParameterHandler;
}

namespace frost
{
  namespace mpm
  {
    /**
     * Subsection "Simulation control": the time span of the run and its time step.
     */
    struct SimulationControl
    {
      double end_time   = 1.0;
      double time_step  = 1e-3;
      double start_time = 0.0;

      static void
      declare_parameters(dealii::ParameterHandler &prm);

      void
      parse_parameters(dealii::ParameterHandler &prm);
    };
  } // namespace mpm
} // namespace frost
