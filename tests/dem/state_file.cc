// A saved and reloaded RVE continues bitwise identically; a truncated, corrupted or foreign state
// file is refused with a clear message.
#include <frost/dem/packing.h>
#include <frost/dem/rve.h>
#include <frost/dem/state_file.h>

#include <frost_tests.h>
#include <fstream>

#include "dem_test_tools.h"

using namespace frost::dem;

int
main()
{
  const RveState state = dem_test::compacted_packing(60, 7);

  Rve original(state);
  for (int k = 0; k < 3; ++k)
    original.apply(Mat2{-2e-5, 1e-5, 0, 1e-5}, 0.0, {50, 0});
  save_state(original.state(), "rve.state");
  Rve restarted(load_state("rve.state"));
  frost_tests::check(serialize_state(restarted.state()) == serialize_state(original.state()),
                     "round trip: the loaded state is bitwise the saved one");
  for (int k = 0; k < 5; ++k)
  {
    original.apply(Mat2{-2e-5, 3e-5, 0, 1e-5}, 0.0, {80, 20});
    restarted.apply(Mat2{-2e-5, 3e-5, 0, 1e-5}, 0.0, {80, 20});
  }
  frost_tests::check(serialize_state(restarted.state()) == serialize_state(original.state()),
                     "a reloaded RVE continues bitwise identically (400 further steps)");

  // The fraction of the ice volume in the grains travels with the state: a frozen RVE with
  // f = 0.083 continues bitwise, with grains grown by f of the ice.
  {
    Rve               frozen(state);
    ContactParameters p = state.parameters;
    p.ice_volume_factor = 0.083;
    frozen.set_parameters(p);
    for (int k = 0; k < 3; ++k)
      frozen.apply(Mat2{}, 0.2 * (k + 1), {50, 0});
    save_state(frozen.state(), "frozen.state");
    Rve reloaded(load_state("frozen.state"));
    frost_tests::check(reloaded.state().parameters.ice_volume_factor == 0.083,
                       "the ice volume factor is saved");
    frozen.apply(Mat2{}, 0.8, {50, 0});
    reloaded.apply(Mat2{}, 0.8, {50, 0});
    frost_tests::check(serialize_state(reloaded.state()) == serialize_state(frozen.state()),
                       "a reloaded frozen RVE with f = 0.083 continues bitwise identically");
  }

  const std::string bytes   = serialize_state(original.state());
  auto              refused = [](const std::string &data, const std::string &label)
  {
    try
    {
      deserialize_state(data, label);
      frost_tests::check(false, label + " is refused");
    }
    catch (const StateFileError &e)
    {
      std::cout << e.what() << std::endl;
      frost_tests::check(true, label + " is refused");
    }
  };
  refused(bytes.substr(0, bytes.size() - 100), "truncated.state");
  std::string corrupted = bytes;
  corrupted[bytes.size() / 2] ^= 0x10;
  refused(corrupted, "corrupted.state");
  refused("#!/bin/sh\necho this is not a state file\n", "foreign.state");
  std::string other_version = bytes;
  other_version[8]          = 9;
  refused(other_version, "version9.state");
  try
  {
    load_state("missing.state");
    frost_tests::check(false, "a missing file is refused");
  }
  catch (const StateFileError &e)
  {
    std::cout << e.what() << std::endl;
    frost_tests::check(true, "a missing file is refused");
  }
  // A generated packing carries no neighbour list; it round-trips as well.
  {
    frost::dem::PackingParameters pk;
    pk.n_grains              = 20;
    const RveState generated = generate_random_packing(pk, ContactParameters{});
    frost_tests::check(
        serialize_state(deserialize_state(serialize_state(generated), "generated")) ==
            serialize_state(generated),
        "a state without a neighbour list round-trips");
  }
  return frost_tests::finish();
}
