// RVE failure (issue 5, item 4). The health check of frost-dem names each way an RVE fails: a cell
// that collapses or blows up (det F out of bounds), NaN, grains that escape (move more than a
// fraction of their radius per DEM step), and an unbalanced force that does not settle (counted in
// consecutive increments, reset by a settled one). In a scene, the first failure stops the run
// with a message naming the material point, its position, the time and the reason, after writing
// a checkpoint of the end of that step; restarted from it with 'keep last stress', the run goes on
// and counts the failed RVE.
#include <frost/base/input_error.h>
#include <frost/dem/rve_health.h>
#include <frost/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <filesystem>
#include <frost_tests.h>
#include <iostream>
#include <limits>
#include <sstream>

#include "consolidation_tools.h"
#include "dem_test_tools.h"

using namespace frost;

namespace
{
  dem::Health
  health_after(dem::RveState state, const dem::Mat2 &grad_u, const dem::HealthLimits &limits)
  {
    dem::Rve      rve(state);
    std::uint32_t unsettled = 0;
    const auto    result    = rve.apply(grad_u, 0.0, {10, 0});
    return dem::check_health(rve, result, limits, unsettled);
  }

  /// Runs the scene; returns the exit code of a RunStopped (0 if it ran to the end) and its
  /// message.
  int
  run(const std::string &text, std::string &message)
  {
    dealii::ParameterHandler prm;
    Scene<2>::declare_parameters(prm);
    prm.parse_input_from_string(text);
    std::ostringstream log;
    auto              *previous = std::cout.rdbuf(log.rdbuf());
    int                code     = 0;
    try
    {
      Scene<2>(prm, MPI_COMM_WORLD).run();
    }
    catch (const RunStopped &e)
    {
      message = e.what();
      code    = e.exit_code;
    }
    std::cout.rdbuf(previous);
    return code;
  }
} // namespace


int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const dem::RveState                      packing = dem_test::compacted_packing(60, 2);
  const dem::HealthLimits                  limits;

  frost_tests::check(health_after(packing, dem::Mat2{}, limits) == dem::Health::ok,
                     "a prepared packing at rest is healthy");
  frost_tests::check(health_after(packing, dem::Mat2{0.5, 0, 0, 0.5}, limits) ==
                         dem::Health::cell_collapses,
                     "a cell stretched to det F = 2.25 has failed (cell out of bounds)");
  frost_tests::check(health_after(packing, dem::Mat2{-0.35, 0, 0, -0.35}, limits) ==
                         dem::Health::cell_collapses,
                     "a cell squeezed to det F = 0.42 has failed (cell collapses)");
  {
    dem::RveState bad = packing;
    bad.grains.vx[0]  = std::numeric_limits<double>::quiet_NaN();
    frost_tests::check(health_after(bad, dem::Mat2{}, limits) == dem::Health::not_finite,
                       "a NaN velocity is detected");
  }
  {
    dem::RveState fast = packing;
    dem::Rve      probe(packing);
    fast.grains.vx[5] = 5 * packing.grains.r[5] / probe.time_step();
    frost_tests::check(health_after(fast, dem::Mat2{}, limits) == dem::Health::grains_escape,
                       "a grain moving five radii per DEM step escapes");
  }
  {
    // Every increment of a loaded packing carries some unbalanced force: with a limit of 0 it
    // counts as unsettled, and the third one in a row fails.
    dem::HealthLimits strict;
    strict.max_unbalanced_force = 0;
    strict.unsettled_increments = 3;
    dem::Rve      rve(packing);
    std::uint32_t unsettled = 0;
    dem::Health   h[3];
    for (auto &v : h)
      v = dem::check_health(rve, rve.apply(dem::Mat2{0, 0, 0, -1e-5}, 0.0), strict, unsettled);
    frost_tests::check(h[0] == dem::Health::ok && h[1] == dem::Health::ok &&
                           h[2] == dem::Health::unsettled,
                       "the third unsettled increment in a row fails");
    unsettled                   = 1;
    strict.max_unbalanced_force = 1e9;
    dem::check_health(rve, rve.apply(dem::Mat2{}, 0.0), strict, unsettled);
    frost_tests::check(unsettled == 0, "a settled increment resets the count");
  }

  // In a scene: 60-grain RVEs whose cells may change their volume by at most 1e-5.
  auto scene = [](const std::string &action, const std::string &restart)
  {
    std::string text = consolidation::column(
        "failing",
        10e3,
        0,
        0.01,
        1e-4,
        "",
        "subsection Material\n  set Effective stress model = DEM RVE\nend\n"
        "subsection DEM RVE\n  subsection Packing\n    set Number of grains = 60\n  end\n"
        "  subsection Failure\n    set Action = " +
            action +
            "\n    set Minimum volume ratio = 0.99999\n    set Maximum volume ratio = 1.00001\n"
            "  end\nend\n"
            "subsection Mechanics\n  set Allow unstable time step = true\nend\n"
            "subsection Checkpoint\n  set Restart from = " +
            restart + "\nend\n");
    return text.substr(text.find('\n') + 1);
  };
  std::string message;
  const int   code = run(scene("stop", ""), message);
  std::cout << "Message: " << message << std::endl;
  frost_tests::check(code == 3, "the run stops with exit status 3");
  frost_tests::check(message.find("the RVE of material point ") == 0 &&
                         message.find(" at (") != std::string::npos &&
                         message.find("), t = ") != std::string::npos &&
                         message.find("failed: the periodic cell collapses") != std::string::npos,
                     "the message names the point, its position, the time and the reason");
  frost_tests::check(std::filesystem::exists("failing/failure-checkpoint/header.bin") &&
                         std::filesystem::exists("failing/failure-checkpoint/state.h5"),
                     "a checkpoint of the end of the failing step is written");
  std::filesystem::remove_all("failure-saved");
  std::filesystem::rename("failing/failure-checkpoint", "failure-saved");
  message.clear();
  frost_tests::check(run(scene("keep last stress", "failure-saved"), message) == 0,
                     "restarted from it with 'keep last stress', the run completes");
  const auto rves = consolidation::read_csv("failing/rves.csv");
  frost_tests::check(!rves.empty() && rves.at("failed").back() >= 1,
                     "rves.csv counts the failed RVEs");
  return frost_tests::finish();
}
