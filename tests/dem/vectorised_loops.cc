// The loops that take two pairs or grains at a time (SSE2) give bitwise the results of the same
// loops one at a time, through freezing, bond formation and breakage, shear and thawing, with an
// odd number of grains so that both the paired body and the single tail of every loop run. The
// health check gives the same verdict both ways, at limits on either side of the fastest grain's
// step in 40 velocity fields, and for a non-finite value or a NaN radius in either lane of the
// paired body or in the tail. And the pairs keep their 40-byte record in a state file, 32-bit
// images included, although a Pair holds its image in 16 bits: an image outside that range is
// refused. (Without SSE2 both runs are
// the scalar loops, and the first check holds trivially.)
#include <frost/dem/packing.h>
#include <frost/dem/rve.h>
#include <frost/dem/rve_health.h>
#include <frost/dem/state_file.h>
#include <frost/dem/vectorisation.h>

#include <cmath>
#include <cstring>
#include <frost_tests.h>

#include "dem_test_tools.h"

using namespace frost::dem;

namespace
{
  /// The largest (|v| dt / r)^2 of @p st, as the health check's scalar loop computes it.
  double
  worst_of(const RveState &st)
  {
    const Grains &g     = st.grains;
    double        worst = 0;
    for (std::size_t k = 0; k < g.size(); ++k)
      worst = std::max(worst,
                       (g.vx[k] * g.vx[k] + g.vy[k] * g.vy[k]) * st.time_step * st.time_step /
                           (g.r[k] * g.r[k]));
    return worst;
  }


  /// Freezing (bonds form), shear and compression (bonds break), thawing (bonds melt). Counts the
  /// calls after which the Verlet list had an odd number of pairs.
  unsigned int
  drive(Rve &rve)
  {
    unsigned int odd = 0;
    for (int call = 0; call < 30; ++call)
    {
      const double S_c = call < 20 ? 0.04 * call : 0.8 - 0.1 * (call - 19);
      rve.apply(Mat2{-4e-4, 6e-4, 1e-4, 2e-4}, S_c, {20, 5});
      odd += rve.state().pairs.size() % 2;
    }
    return odd;
  }
} // namespace

int
main()
{
  const RveState prepared = dem_test::bonded_packing(41, 3, 5e5);
  Rve            paired(prepared), single(prepared);
  set_vectorised_loops(true);
  const unsigned int odd_paired = drive(paired);
  set_vectorised_loops(false);
  const unsigned int odd_single = drive(single);
  set_vectorised_loops(true);

  frost_tests::check(serialize_state(paired.state()) == serialize_state(single.state()),
                     "41 grains, 750 DEM steps: two at a time and one at a time give bitwise "
                     "the same state");
  frost_tests::check(odd_paired > 0 && odd_paired < 30 && odd_paired == odd_single,
                     "the Verlet list had an odd number of pairs after some calls, and an even "
                     "number after others");
  const BondCounters &b = paired.result().bonds;
  frost_tests::check(b.formed > 0 && b.broken_tension + b.broken_shear > 0 && b.melted > 0,
                     "bonds formed, broke and melted on the way");

  // The health check: the largest (|v| dt / r)^2, computed here as the scalar loop does, and
  // limits a few roundings on either side of it; then a NaN velocity or an infinite position in
  // the first grain (the paired body) or the last (the tail).
  {
    const RveState &st       = paired.state();
    const Grains   &g        = st.grains;
    auto            verdicts = [](const Rve &rve, const HealthLimits &limits)
    {
      std::uint32_t unsettled_paired = 0, unsettled_single = 0;
      set_vectorised_loops(true);
      const Health a = check_health(rve, rve.result(), limits, unsettled_paired);
      set_vectorised_loops(false);
      const Health b = check_health(rve, rve.result(), limits, unsettled_single);
      set_vectorised_loops(true);
      return std::make_pair(a, b);
    };
    // 40 velocity fields (the state's, each grain's scaled by a factor of its own), each
    // checked at 33 limits whose squares step across the fastest grain's value one rounding at a
    // time: an expression rounded otherwise than the scalar loop's moves the verdict's flip.
    unsigned int  agree = 0, escapes = 0, oks = 0;
    std::uint64_t lcg  = 12345;
    auto          draw = [&lcg]()
    {
      lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
      return 0.5 + double(lcg >> 11) * 0x1p-53;
    };
    for (int trial = 0; trial < 40; ++trial)
    {
      RveState field = st;
      for (std::size_t k = 0; k < g.size(); ++k)
      {
        const double f = draw();
        field.grains.vx[k] *= f;
        field.grains.vy[k] *= f;
      }
      const Rve rve(field);
      double    limit = std::sqrt(worst_of(rve.state()));
      for (int k = 0; k < 16; ++k)
        limit = std::nextafter(limit, 0.0);
      for (int k = 0; k <= 32; ++k, limit = std::nextafter(limit, 1.0))
      {
        HealthLimits limits;
        limits.max_unbalanced_force  = 1e300;
        limits.max_step_displacement = limit;
        const auto v                 = verdicts(rve, limits);
        agree += v.first == v.second;
        escapes += v.first == Health::grains_escape;
        oks += v.first == Health::ok;
      }
    }
    frost_tests::check(agree == 40 * 33 && escapes > 0 && oks > 0,
                       "the health check's verdict is the same two at a time and one at a time "
                       "for 40 velocity fields at 33 limits about each one's fastest grain, some "
                       "passed, some not");
    // Grains 0 and 1 (the two lanes of the first pair), n - 3 and n - 2 (the last pair) and
    // n - 1 (the tail).
    const std::size_t n          = g.size();
    const auto        picks      = {std::size_t(0), std::size_t(1), n - 3, n - 2, n - 1};
    unsigned int      not_finite = 0, same = 0, escapes_nan = 0;
    for (const std::size_t k : picks)
    {
      for (const int field : {0, 1, 2, 3})
      {
        RveState bad = st;
        if (field == 0)
          bad.grains.vx[k] = std::nan("");
        else if (field == 1)
          bad.grains.sx[k] = HUGE_VAL;
        else if (field == 2)
          bad.grains.sy[k] = -HUGE_VAL;
        else
          bad.grains.vx[k] = 1e200; // finite, but its square is not
        const Rve  broken(bad);
        const auto v = verdicts(broken, HealthLimits{});
        not_finite += v.first == Health::not_finite && v.second == Health::not_finite;
      }
      // A NaN radius drops its grain from the largest step both ways (std::max keeps what it
      // has), at a limit the other grains exceed.
      RveState bad    = st;
      bad.grains.r[k] = std::nan("");
      const Rve    odd(bad);
      HealthLimits low;
      low.max_unbalanced_force  = 1e300;
      low.max_step_displacement = 0.25 * std::sqrt(worst_of(st));
      const auto v              = verdicts(odd, low);
      same += v.first == v.second;
      escapes_nan += v.first == Health::grains_escape;
    }
    frost_tests::check(not_finite == 20,
                       "a NaN velocity, an infinite position along x or y, or a velocity whose "
                       "square overflows, in either lane of the first or the last pair or in the "
                       "tail, is not finite both ways");
    frost_tests::check(same == 5 && escapes_nan == 5,
                       "a NaN radius there gives the same verdict both ways: the other grains "
                       "escape");
  }

  // A state file holds a pair as 40 bytes: grains, two 32-bit images, ft, gap0, flags, padding.
  RveState state          = paired.state();
  state.pairs[0].image_x  = -3;
  state.pairs[0].image_y  = 2;
  state.pairs[0].ft       = 1.234567890123e-7; // a value to find the record by
  const std::string bytes = serialize_state(state);
  RveState          fewer = state;
  fewer.pairs.pop_back();
  frost_tests::check(bytes.size() - serialize_state(fewer).size() == 40,
                     "a pair takes 40 bytes in a state file");
  const double ft       = state.pairs[0].ft;
  const auto   ft_pos   = bytes.find(std::string(reinterpret_cast<const char *>(&ft), sizeof(ft)));
  std::int32_t image[2] = {0, 0};
  if (ft_pos != std::string::npos && ft_pos >= 8)
    std::memcpy(image, bytes.data() + ft_pos - 8, sizeof(image));
  frost_tests::check(image[0] == -3 && image[1] == 2,
                     "its images are 32-bit integers ahead of its tangential force");
  frost_tests::check(serialize_state(deserialize_state(bytes, "memory")) == bytes,
                     "the state reads back bitwise");

  // The same record with an image of 40000, the checksum made valid again.
  std::string  altered = bytes;
  std::int32_t large   = 40000;
  if (ft_pos != std::string::npos && ft_pos >= 8)
    std::memcpy(&altered[ft_pos - 8], &large, sizeof(large));
  const std::uint64_t checksum = fnv1a(altered.data(), altered.size() - sizeof(std::uint64_t));
  std::memcpy(&altered[altered.size() - sizeof(checksum)], &checksum, sizeof(checksum));
  std::string message;
  try
  {
    deserialize_state(altered, "memory");
  }
  catch (const std::exception &e)
  {
    message = e.what();
  }
  std::cout << "refused: " << message << std::endl;
  frost_tests::check(message.find("periodic image is outside [-32768, 32767]") != std::string::npos,
                     "an image that does not fit 16 bits is refused with its own message");
  return frost_tests::finish();
}
