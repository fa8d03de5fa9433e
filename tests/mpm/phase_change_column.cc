// Freezing and thawing of a saturated soil column (9 m deep, 0.2 m cells, 2 x 2 points per cell,
// GIMP, APIC, dt = 1e-4 s; physical heat capacities, Table 2's conductivities times 365 x 86400)
// against the independent enthalpy reference of contrib/reference at 0.05 m cells:
// 1. the top held at -5 C from exactly 0 C, the case that stalled (before the enthalpy form, the
//    temperatures stopped changing after 0.02 s with the front at 0.45 m: the first point below
//    the boundary sat at -4.38 C and the ones below at 0 C);
// 2. the same from 1e-6 C: the answer is continuous in the initial temperature;
// 3. a frozen column (-5 C) thawed from a +5 C top.
// Each: the front (S_l = 1/2) within one point spacing (0.1 m) of the reference; every point's
// temperature within 0.15 C of it from t = 0.05 s on (the thaw: from t = 0.5 s; before that the
// thawed layer is 2-5 cells thick, and the independent enthalpy scheme at 0.2 m misses the
// bound by as much, up to 0.47 C: Frost is compared with it instead; doc/mpm.md).
#include <freezing_column.h>
#include <frost_tests.h>
#include <map>

namespace
{
  /**
   * Every point within 0.15 C of the reference from @p bound_from on, and the front within one
   * point spacing at every time. With @p same_resolution_fd, also no further from the reference
   * than 1.25 times the independent finite volumes at Frost's own cell size (0.2 m): what an
   * enthalpy scheme on nodes 0.2 m apart makes of a front, where the bound is tighter.
   */
  void
  check_against_reference(const std::string                    &label,
                          const freezing_column::Case          &c,
                          const std::vector<double>            &times,
                          const double                          bound_from,
                          const bool                            same_resolution_fd,
                          std::map<unsigned long long, double> *last = nullptr)
  {
    using Layout = frost::mpm::PropertyLayout<2>;
    frost_reference::Solver coarse(freezing_column::reference_material(c),
                                   c.H,
                                   0,
                                   static_cast<unsigned int>(std::lround(c.H / c.h)),
                                   0,
                                   [&](double, double) { return c.reference_T0; });
    coarse.add_fixed_temperature(
        {{static_cast<unsigned int>(std::lround(c.H / c.h))}, c.top_value});
    std::vector<double> coarse_error;
    const auto          keep = [&](const double                         t,
                          const frost::mpm::MaterialPoints<2> &points,
                          const frost_reference::Solver       &reference)
    {
      if (last != nullptr)
        for (const auto &p : points.particle_handler)
          (*last)[p.get_id()] = p.get_properties()[Layout::temperature];
      if (!same_resolution_fd)
        return;
      coarse.advance_to(t);
      double e = 0;
      for (const auto &p : points.particle_handler)
      {
        const double y = p.get_location()[1];
        e              = freezing_column::worst(
            e,
            std::abs(coarse.temperature_at(y) - reference.temperature_at(y)));
      }
      coarse_error.push_back(e);
    };
    unsigned int k = 0;
    for (const auto &s : freezing_column::run(c, times, keep))
    {
      const std::string at = label + ", t = " + frost_tests::sig(s.time, 2) + " s: ";
      if (s.time >= bound_from - 1e-12)
        frost_tests::check(s.max_error <= 0.15,
                           at + "largest |T - T_ref| = " + frost_tests::sig(s.max_error, 2) +
                               " C <= 0.15 C");
      if (same_resolution_fd)
        frost_tests::check(s.max_error <= 1.25 * coarse_error[k],
                           at + "largest |T - T_ref| = " + frost_tests::sig(s.max_error, 2) +
                               " C, finite volumes at 0.2 m: " +
                               frost_tests::sig(coarse_error[k], 2) + " C (at most 1.25 times)");
      frost_tests::check(std::abs(s.front - s.front_ref) <= 0.1,
                         at + "front " + frost_tests::sig(s.front, 3) + " m, reference " +
                             frost_tests::sig(s.front_ref, 3) + " m (within 0.1 m)");
      ++k;
    }
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  freezing_column::Case                    c;
  c.reference_cells = 180;

  std::map<unsigned long long, double> from_zero, from_tiny;
  check_against_reference("cooled from 0 C", c, {0.05, 0.1, 0.2}, 0.05, false, &from_zero);

  c.initial_temperature = "1e-6";
  c.reference_T0        = 1e-6;
  check_against_reference("cooled from 1e-6 C", c, {0.05, 0.1, 0.2}, 0.05, false, &from_tiny);
  double largest = 0;
  for (const auto &[id, T] : from_zero)
    largest = freezing_column::worst(largest, std::abs(T - from_tiny.at(id)));
  frost_tests::check(largest < 1e-2,
                     "T0 = 0 and T0 = 1e-6 C: largest difference at t = 0.2 s below 0.01 C (" +
                         std::string(largest < 1e-3 ? "below 1e-3" : "above 1e-3") + ")");

  c.initial_temperature = "-5";
  c.reference_T0        = -5;
  c.top                 = "5";
  c.top_value           = [](double) { return 5.0; };
  check_against_reference("thawed from -5 C", c, {0.05, 0.2, 0.5}, 0.5, true);
  return frost_tests::finish();
}
