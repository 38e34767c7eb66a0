// --set dotted.path=value overrides.

#include <gtest/gtest.h>

#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

const char* const kWorld =
    "obstacles:\n"
    "  - ellipsoid: {position: [20, 0, 5]}\n"
    "  - cylinder: {position: [40, 0, 5]}\n"
    "mission: {duration: 30}\n";

TEST(Overrides, ScalarsOfEveryType) {
  const LoadedWorld w =
      LoadWorldString(kWorld, "w.yaml",
                      {"mission.duration=45.5", "render.width=320", "render.video=false",
                       "name=from-cli", "vehicle.actuation.kind=fully_actuated", "noise.seed=7"});
  EXPECT_EQ(w.spec.mission.duration, 45.5);
  EXPECT_EQ(w.spec.render.width, 320);
  EXPECT_FALSE(w.spec.render.video);
  EXPECT_EQ(w.spec.name, "from-cli");
  EXPECT_EQ(w.spec.vehicle.actuation.kind, "fully_actuated");
  EXPECT_EQ(w.spec.noise.seed, 7u);
}

TEST(Overrides, ListsIndicesAndNewKeys) {
  const LoadedWorld w = LoadWorldString(
      kWorld, "w.yaml",
      {"obstacles[1].cylinder.radii=[3, 4]", "environment.current.velocity=[0.1, 0, 0]",
       "obstacles[0].ellipsoid.motion.velocity=[0,-0.5,0]", "mission.goal.position=[60, 0, 5]"});
  EXPECT_EQ(std::get<CylinderSpec>(w.spec.obstacles[1]).radii, Eigen::Vector2d(3, 4));
  EXPECT_EQ(std::get<EllipsoidSpec>(w.spec.obstacles[0]).motion.velocity, Vec3(0, -0.5, 0));
  EXPECT_EQ(std::get<EllipsoidSpec>(w.spec.obstacles[0]).position, Vec3(20, 0, 5));
  EXPECT_EQ(w.spec.environment.current.velocity, Vec3(0.1, 0, 0));
  ASSERT_TRUE(w.spec.mission.goal.has_value());
  EXPECT_EQ(w.spec.mission.goal->position, Vec3(60, 0, 5));
  EXPECT_EQ(w.locations.Find("mission.goal.position").file, "<command line>");
}

TEST(Overrides, IndexEqualToLengthAppends) {
  const LoadedWorld w =
      LoadWorldString(kWorld, "w.yaml", {"obstacles[2].ellipsoid={position: [80, 0, 5]}"});
  ASSERT_EQ(w.spec.obstacles.size(), 3u);
  EXPECT_EQ(std::get<EllipsoidSpec>(w.spec.obstacles[2]).position, Vec3(80, 0, 5));
}

TEST(Overrides, IndexCreatesAListThatIsNotInTheFile) {
  const LoadedWorld w = LoadWorldString(
      kWorld, "w.yaml", {"expect.states[0].variable=u", "expect.states[0].min=0.5"});
  ASSERT_EQ(w.spec.expect.states.size(), 1u);
  EXPECT_EQ(w.spec.expect.states[0].variable, "u");
  EXPECT_EQ(w.spec.expect.states[0].min, 0.5);
}

TEST(Overrides, MapValuesMergeAndListValuesReplace) {
  const LoadedWorld w =
      LoadWorldString(kWorld, "w.yaml", {"mission={stop_at_goal: false}", "obstacles=[]"});
  EXPECT_EQ(w.spec.mission.duration, 30.0);
  EXPECT_FALSE(w.spec.mission.stop_at_goal);
  EXPECT_TRUE(w.spec.obstacles.empty());
}

TEST(Overrides, LaterOverridesWin) {
  const LoadedWorld w =
      LoadWorldString(kWorld, "w.yaml", {"mission.duration=10", "mission.duration=12"});
  EXPECT_EQ(w.spec.mission.duration, 12.0);
}

TEST(Overrides, ValueTextAfterTheFirstEqualsSignIsTheValue) {
  const LoadedWorld w = LoadWorldString(kWorld, "w.yaml", {"name=a=b"});
  EXPECT_EQ(w.spec.name, "a=b");
}

TEST(Overrides, BadValueIsLocatedInTheOverrideString) {
  try {
    LoadWorldString(kWorld, "w.yaml", {"obstacles[0].ellipsoid.radii=[1, 2, x]"});
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_EQ(std::string(e.what()),
              "<command line>:1:37: obstacles[0].ellipsoid.radii[2]: expected a number, got 'x'");
  }
}

TEST(Overrides, IndexIntoAMapIsAnError) {
  try {
    LoadWorldString(kWorld, "w.yaml", {"mission[0]=1"});
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("mission[0]: expected a list to index into, got a map"),
              std::string::npos)
        << e.what();
  }
}

TEST(Overrides, MalformedPaths) {
  for (const char* bad : {"=1", "a.=1", "a[=1", "a[x]=1", "a[1]b=1", ".a=1"}) {
    SCOPED_TRACE(bad);
    try {
      LoadWorldString(kWorld, "w.yaml", {bad});
      FAIL();
    } catch (const SpecError& e) {
      EXPECT_NE(std::string(e.what()).find("expected an override key path like a.b[2].c"),
                std::string::npos)
          << e.what();
      EXPECT_EQ(e.where().file, "<command line>");
    }
  }
}

}  // namespace
}  // namespace auvsim
