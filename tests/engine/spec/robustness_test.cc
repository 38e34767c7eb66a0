// Mutated world text either loads (and then round-trips exactly) or fails with a SpecError;
// never another exception or a crash (run under ASan/UBSan in CI).

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

const char* const kSeed = R"(name: seed
vehicle:
  actuation: {kind: underactuated, thrust: {min: 0, max: 9, rate: 2}}
  initial: {x: 0, y: 0, z: 5, u: 1.5}
environment: {seabed_depth: .inf, current: {velocity: [0.1, 0, 0]}}
obstacles:
  - ellipsoid: &rock {position: [20, 0, 5], radii: [2, 3, 2], motion: {stop: never}}
  - ellipsoid: {<<: *rock, position: [30, 0, 5]}
  - cylinder: {position: [40, 0, 5], radii: [1, 2], height: 4}
  - mesh: {file: rock.obj, scale: [1, 1, 1]}
mission:
  duration: 30
  goal: {position: [60, 0, 5], tolerance: 1}
controller:
  kind: open_loop
  schedule:
    - {t: 0, inputs: [5, 0, 0]}
    - {t: 10, inputs: [5, 0.1, 0]}
expect:
  collisions: 0
  states: [{variable: u, stat: mean, min: 1}]
)";

TEST(Robustness, MutatedWorldsLoadAndRoundTripOrFailCleanly) {
  std::mt19937 rng(2024);
  const std::string alphabet = "{}[]:,-&*<>!|'\"#\n .0123456789e+abcinfx\t\\";
  int loaded = 0, rejected = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    std::string text = kSeed;
    const int edits = 1 + static_cast<int>(rng() % 2);
    for (int e = 0; e < edits; ++e) {
      const size_t at = rng() % text.size();
      switch (rng() % 3) {
        case 0:
          text[at] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          text.erase(at, 1 + rng() % 3);
          break;
        default:
          text.insert(at, 1, alphabet[rng() % alphabet.size()]);
      }
    }
    try {
      const LoadedWorld w = LoadWorldString(text, "mutant.yaml", {}, "/nonexistent");
      const std::string written = WriteWorldYaml(w.spec);
      const LoadedWorld again = LoadWorldString(written, "again.yaml", {}, "/nonexistent");
      ASSERT_EQ(WriteWorldYaml(again.spec), written) << text;
      ++loaded;
    } catch (const SpecError& e) {
      ASSERT_FALSE(std::string(e.what()).empty());
      ++rejected;
    }
  }
  // Both outcomes must actually occur, or the mutations are not exercising the loader.
  EXPECT_GT(loaded, 20);
  EXPECT_GT(rejected, 100);
}

}  // namespace
}  // namespace auvsim
