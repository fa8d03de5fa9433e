#include <frost/dem/state_arrays.h>

namespace frost
{
  namespace dem
  {
    // A new array of Grains must be listed below.
    static_assert(sizeof(Grains) == 13 * sizeof(std::vector<double>),
                  "state_arrays() lists the arrays of Grains");

    std::array<const std::vector<double> *, n_state_arrays>
    state_arrays(const RveState &state)
    {
      const Grains &g = state.grains;
      return {&g.vx,
              &g.vy,
              &g.omega,
              &g.rotation,
              &g.fx,
              &g.fy,
              &g.torque,
              &g.inv_mass,
              &g.inv_inertia,
              &g.sx,
              &g.sy,
              &g.r0,
              &g.r,
              &state.list_sx,
              &state.list_sy,
              &state.list_r};
    }
  } // namespace dem
} // namespace frost
