// Expansion of sweep files into runs, against manifests counted by hand, and the validation of
// every run against its base world.

#include "sweep/expansion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sweep/manifest_csv.h"

namespace auvsim {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kWorlds = std::filesystem::path(AUVSIM_SOURCE_DIR) / "worlds";

Manifest Expand(const std::string& text) {
  return ExpandSweep(ReadSweepString(text, "s.yaml", kWorlds));
}

TEST(Expansion, GridIsTheProductWithTheFirstKeySlowest) {
  const Manifest m = Expand("world: w.yaml\nset: {s: 0}\ngrid:\n  a: [1, 2]\n  b: [x, y, z]\n");
  EXPECT_EQ(ManifestToCsv(m),
            "run,s,a,b\n"
            "0000,0,1,x\n"
            "0001,0,1,y\n"
            "0002,0,1,z\n"
            "0003,0,2,x\n"
            "0004,0,2,y\n"
            "0005,0,2,z\n");
}

TEST(Expansion, ZipTakesRowsTogetherAndMultipliesTheGrid) {
  const Manifest m =
      Expand("world: w.yaml\ngrid: {g: [1, 2]}\nzip:\n  a: [1, 2, 3]\n  b: ['p, q', r, s]\n");
  EXPECT_EQ(ManifestToCsv(m),
            "run,g,a,b\n"
            "0000,1,1,\"'p, q'\"\n"
            "0001,1,2,r\n"
            "0002,1,3,s\n"
            "0003,2,1,\"'p, q'\"\n"
            "0004,2,2,r\n"
            "0005,2,3,s\n");
}

TEST(Expansion, ReplicatesGetDerivedSeedsSharedByEveryPoint) {
  const Manifest m = Expand("world: w.yaml\nseed: 5\nreplicates: 3\ngrid: {a: [1, 2]}\n");
  ASSERT_EQ(m.runs.size(), 6u);
  ASSERT_EQ(m.keys, (std::vector<std::string>{"a", "noise.seed"}));
  std::set<std::string> seeds;
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(m.runs[r].values[1], std::to_string(ReplicateSeed(5, r)));
    EXPECT_EQ(m.runs[3 + r].values[1], m.runs[r].values[1]);  // same seeds at a = 2
    seeds.insert(m.runs[r].values[1]);
  }
  EXPECT_EQ(seeds.size(), 3u);
  EXPECT_NE(ReplicateSeed(5, 0), ReplicateSeed(6, 0));
}

TEST(Expansion, DrawsAreReproducibleWithinBoundsAndSharedAcrossPoints) {
  const std::string text = R"(world: w.yaml
seed: 11
grid: {kind: [mpc, gp_mpc]}
random:
  samples: 200
  draw:
    u: {uniform: [-0.3, 0.3]}
    n: {normal: {mean: 1, std: 2, min: 0, max: 1.5}}
    c: {choice: [a, b, c]}
)";
  const Manifest m = Expand(text);
  ASSERT_EQ(m.runs.size(), 400u);
  EXPECT_EQ(m.runs.back().id, "0399");
  EXPECT_EQ(ManifestToCsv(m), ManifestToCsv(Expand(text)));
  std::set<std::string> choices;
  double sum_u = 0;
  for (size_t i = 0; i < 200; ++i) {
    const auto& first = m.runs[i].values;
    const auto& second = m.runs[200 + i].values;
    EXPECT_EQ(first[0], "mpc");
    EXPECT_EQ(second[0], "gp_mpc");
    EXPECT_EQ(std::vector(first.begin() + 1, first.end()),
              std::vector(second.begin() + 1, second.end()));  // paired samples
    const double u = std::stod(first[1]);
    const double n = std::stod(first[2]);
    EXPECT_GE(u, -0.3);
    EXPECT_LT(u, 0.3);
    EXPECT_GE(n, 0.0);
    EXPECT_LE(n, 1.5);
    sum_u += u;
    choices.insert(first[3]);
  }
  EXPECT_EQ(choices, (std::set<std::string>{"a", "b", "c"}));
  EXPECT_NEAR(sum_u / 200, 0.0, 0.05);  // 4.2 standard errors of a uniform mean
  // A different master seed draws different values; adding a draw moves no other draw.
  const Manifest other = Expand(text.substr(0, text.find("seed: 11")) + "seed: 12" +
                                text.substr(text.find("seed: 11") + 8));
  EXPECT_NE(other.runs[0].values[1], m.runs[0].values[1]);
  const Manifest more = Expand(text + "    extra: {uniform: [0, 1]}\n");
  EXPECT_EQ(more.runs[7].values[1], m.runs[7].values[1]);
  EXPECT_EQ(more.runs[7].values[3], m.runs[7].values[3]);
}

TEST(Expansion, NoAxesIsOneRunOfTheBaseWorld) {
  const Manifest m = Expand("world: w.yaml\n");
  ASSERT_EQ(m.runs.size(), 1u);
  EXPECT_TRUE(m.keys.empty());
  EXPECT_TRUE(m.Overrides(0).empty());
}

TEST(Expansion, RunIdsWidenPastTenThousand) {
  const Manifest m =
      Expand("world: w.yaml\nrandom: {samples: 12000, draw: {a: {uniform: [0, 1]}}}\n");
  EXPECT_EQ(m.runs.front().id, "00000");
  EXPECT_EQ(m.runs.back().id, "11999");
}

std::string ValidationError(const std::string& text) {
  const SweepSpec spec = ReadSweepString(text, "s.yaml", kWorlds);
  try {
    ValidateAgainstWorld(spec, ExpandSweep(spec));
  } catch (const SpecError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Validation, AcceptsKeysAndValuesTheWorldTakes) {
  EXPECT_EQ(
      ValidationError("world: remus_straight.yaml\nreplicates: 2\n"
                      "grid: {mission.duration: [1, 2]}\n"
                      "random: {samples: 3, draw: {vehicle.initial.y: {uniform: [-1, 1]}}}\n"),
      "no error");
}

TEST(Validation, PointsAtTheSweepEntryAndQuotesTheWorld) {
  // A key the world does not have.
  std::string e = ValidationError("world: remus_straight.yaml\ngrid: {vehicle.initial.uu: [1]}\n");
  EXPECT_THAT(e, HasSubstr("s.yaml:2:8: vehicle.initial.uu: run 0000"));
  EXPECT_THAT(e, HasSubstr("unknown key 'uu'"));
  // A value the world rejects, in the second run only.
  e = ValidationError("world: remus_straight.yaml\ngrid: {mission.duration: [1, -2]}\n");
  EXPECT_THAT(e, HasSubstr("s.yaml:2:8: mission.duration: run 0001"));
  // A draw whose bounds reach outside what the world accepts.
  e = ValidationError(
      "world: remus_straight.yaml\nrandom:\n  samples: 50\n  draw:\n"
      "    mission.duration: {uniform: [-5, 10]}\n");
  EXPECT_THAT(e, HasSubstr("s.yaml:5:5: mission.duration: run 00"));
  // The base world itself.
  e = ValidationError("world: no_such_world.yaml\n");
  EXPECT_THAT(e, HasSubstr("s.yaml:1:8: world: base world:"));
}

}  // namespace
}  // namespace auvsim
