// The loops that take two pairs or grains at a time (SSE2) give bitwise the results of the same
// loops one at a time, through freezing, bond formation and breakage, shear and thawing, with an
// odd number of grains so that both the paired body and the single tail of every loop run. And
// the pairs keep their 40-byte record in a state file, 32-bit images included, although a Pair
// holds its image in 16 bits: an image outside that range is refused. (Without SSE2 both runs are
// the scalar loops, and the first check holds trivially.)
#include <frost/dem/packing.h>
#include <frost/dem/rve.h>
#include <frost/dem/state_file.h>
#include <frost/dem/vectorisation.h>

#include <cstring>
#include <frost_tests.h>

#include "dem_test_tools.h"

using namespace frost::dem;

namespace
{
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
