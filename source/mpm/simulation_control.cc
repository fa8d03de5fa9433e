#include <frost/base/input_error.h>
#include <frost/mpm/simulation_control.h>

#include <deal.II/base/parameter_handler.h>

namespace frost
{
  namespace mpm
  {
    void
    SimulationControl::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Simulation control");
      prm.declare_entry("End time",
                        "1",
                        dealii::Patterns::Double(0.0),
                        "Simulated time at which the run ends (s).");
      prm.declare_entry("Time step",
                        "1e-3",
                        dealii::Patterns::Double(0.0),
                        "MPM time step (s); must be positive.");
      prm.declare_entry("Start time",
                        "0",
                        dealii::Patterns::Double(),
                        "Time at which the run starts (s). A negative start is a preparation "
                        "stage (for example the 100 kPa surcharge of Sec. 6.1 with boundary "
                        "values that switch at t = 0): displacements and strains are reset at "
                        "t = 0, and probes and snapshots start there.");
      prm.leave_subsection();
    }


    void
    SimulationControl::parse_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("Simulation control");
      end_time   = prm.get_double("End time");
      time_step  = prm.get_double("Time step");
      start_time = prm.get_double("Start time");
      prm.leave_subsection();
      if (!(start_time < end_time))
        throw InputError("Entries 'Simulation control/Start time' = " + std::to_string(start_time) +
                         " and 'End time' = " + std::to_string(end_time) +
                         ": the run must end after it starts.");
      if (!(time_step > 0))
        throw InputError("Entry 'Simulation control/Time step' is " + std::to_string(time_step) +
                         ": it must be positive.");
    }
  } // namespace mpm
} // namespace frost
