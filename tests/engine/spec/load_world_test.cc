// Positive loading: defaults, the world name, the source map, LoadWorldFile.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

TEST(LoadWorld, EmptyMapGivesTheInClassDefaults) {
  const LoadedWorld w = LoadWorldString("{}", "w.yaml");
  const WorldSpec defaults;
  EXPECT_EQ(w.spec.name, "world");
  EXPECT_EQ(w.spec.vehicle.actuation.kind, defaults.vehicle.actuation.kind);
  EXPECT_EQ(w.spec.vehicle.actuation.tau_max, defaults.vehicle.actuation.tau_max);
  EXPECT_EQ(w.spec.vehicle.coefficients.Xuu, defaults.vehicle.coefficients.Xuu);
  EXPECT_EQ(w.spec.environment.seabed_depth, kInf);
  EXPECT_TRUE(w.spec.obstacles.empty());
  EXPECT_FALSE(w.spec.mission.goal.has_value());
  EXPECT_EQ(w.spec.controller.period, defaults.controller.period);
  EXPECT_EQ(w.spec.render.width, defaults.render.width);
}

TEST(LoadWorld, AbsentKeysKeepDefaultsNextToGivenOnes) {
  const LoadedWorld w = LoadWorldString(
      "name: trial\nvehicle:\n  actuation:\n    thrust: {max: 5}\n  initial: {z: 3, u: 1.5}\n",
      "w.yaml");
  EXPECT_EQ(w.spec.name, "trial");
  EXPECT_EQ(w.spec.vehicle.actuation.thrust.max, 5.0);
  EXPECT_EQ(w.spec.vehicle.actuation.thrust.min, 0.0);
  EXPECT_EQ(w.spec.vehicle.actuation.rudder.max, 0.2374);
  EXPECT_EQ(w.spec.vehicle.initial.z, 3.0);
  EXPECT_EQ(w.spec.vehicle.initial.u, 1.5);
  EXPECT_EQ(w.spec.vehicle.initial.x, 0.0);
}

TEST(LoadWorld, AcceptsYamlNumberAndBooleanSpellings) {
  const LoadedWorld w = LoadWorldString(
      "environment: {seabed_depth: +.INF, water_density: +1.03e3}\n"
      "vehicle: {initial: {x: .5, y: -2, z: 1e-400}, actuation: {propeller_torque: False}}\n"
      "render: {video: TRUE, plots: false}\n",
      "w.yaml");
  EXPECT_EQ(w.spec.environment.seabed_depth, kInf);
  EXPECT_EQ(w.spec.environment.water_density, 1030.0);
  EXPECT_EQ(w.spec.vehicle.initial.x, 0.5);
  EXPECT_EQ(w.spec.vehicle.initial.y, -2.0);
  EXPECT_EQ(w.spec.vehicle.initial.z, 0.0);  // underflows to zero, which is finite
  EXPECT_FALSE(w.spec.vehicle.actuation.propeller_torque);
  EXPECT_TRUE(w.spec.render.video);
  EXPECT_FALSE(w.spec.render.plots);
}

TEST(LoadWorld, OverflowIsInfinityWhereInfinityIsAllowed) {
  const LoadedWorld w = LoadWorldString("environment: {seabed_depth: 1e400}\n", "w.yaml");
  EXPECT_EQ(w.spec.environment.seabed_depth, kInf);
}

TEST(LoadWorld, NullClearsAnOptional) {
  const LoadedWorld w =
      LoadWorldString("mission: {goal: {position: [5, 0, 0]}}\n", "w.yaml", {"mission.goal=null"});
  EXPECT_FALSE(w.spec.mission.goal.has_value());
}

TEST(LoadWorld, ReadsEveryObstacleKind) {
  const LoadedWorld w = LoadWorldString(
      "obstacles:\n"
      "  - ellipsoid: {position: [10, 0, 5], radii: [1, 2, 3]}\n"
      "  - cylinder: {position: [20, 0, 5], radii: [1, 2], height: 4}\n"
      "  - mesh: {file: rock.obj, scale: [2, 2, 2]}\n",
      "w.yaml");
  ASSERT_EQ(w.spec.obstacles.size(), 3u);
  EXPECT_EQ(std::get<EllipsoidSpec>(w.spec.obstacles[0]).radii, Vec3(1, 2, 3));
  EXPECT_EQ(std::get<CylinderSpec>(w.spec.obstacles[1]).height, 4.0);
  EXPECT_EQ(std::get<MeshSpec>(w.spec.obstacles[2]).file, "rock.obj");
  EXPECT_EQ(std::get<MeshSpec>(w.spec.obstacles[2]).scale, Vec3(2, 2, 2));
}

TEST(LoadWorld, SourceMapLocatesKeysElementsAndFallsBackToAncestors) {
  const LoadedWorld w = LoadWorldString(
      "name: m\nobstacles:\n  - ellipsoid:\n      radii: [1, 2, 3]\nvehicle:\n  initial: {x: 9}\n",
      "w.yaml");
  const SourceLocation radii = w.locations.Find("obstacles[0].ellipsoid.radii");
  EXPECT_EQ(radii.file, "w.yaml");
  EXPECT_EQ(radii.line, 4);
  EXPECT_EQ(radii.column, 7);
  const SourceLocation second = w.locations.Find("obstacles[0].ellipsoid.radii[1]");
  EXPECT_EQ(second.line, 4);
  EXPECT_EQ(second.column, 18);
  EXPECT_EQ(w.locations.Find("obstacles[0]").line, 3);
  EXPECT_EQ(w.locations.Find("vehicle.initial.x").column, 13);
  // Not written in the file: the nearest written ancestor.
  const SourceLocation absent = w.locations.Find("vehicle.initial.y");
  EXPECT_EQ(absent.line, 6);
  EXPECT_EQ(absent.column, 3);
  EXPECT_EQ(w.locations.Find("render.width").file, "w.yaml");
}

TEST(LoadWorld, FileNameGivesTheDefaultNameAndLocations) {
  const fs::path dir = fs::path(::testing::TempDir()) / "auvsim_load_world_test";
  fs::create_directories(dir);
  const fs::path file = dir / "harbour_run.yaml";
  std::ofstream(file) << "mission:\n  duration: -1\n";
  try {
    LoadWorldFile(file);
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ":2:13: mission.duration:", 0), 0u)
        << e.what();
  }
  std::ofstream(file) << "mission:\n  duration: 30\n";
  const LoadedWorld w = LoadWorldFile(file);
  EXPECT_EQ(w.spec.name, "harbour_run");
  EXPECT_EQ(w.spec.mission.duration, 30.0);
  EXPECT_EQ(w.file, file);
  fs::remove_all(dir);
}

TEST(LoadWorld, MissingFileIsASpecError) {
  try {
    LoadWorldFile("/nonexistent/world.yaml");
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/world.yaml: expected a readable world file, got "
              "'/nonexistent/world.yaml' (not found)");
  }
}

TEST(LoadWorld, MpcWorldWithMatchingSizesLoads) {
  const LoadedWorld w = LoadWorldString(
      "vehicle: {actuation: {kind: fully_actuated}}\n"
      "controller:\n  kind: gp_mpc\n  mpc:\n    model: tracking_6dof\n"
      "    Q: [1, 1, 1, 1, 1, 1, 10, 10, 10, 1, 1, 1]\n    R: [1, 1, 1, 1, 1, 1]\n"
      "    S: [0, 0, 0, 0, 0, 0]\n    input_min: [-1, -1, -1, -1, -1, -1]\n"
      "    input_max: [1, 1, 1, 1, 1, 1]\n"
      "    state_min: [-.inf, -.inf, -.inf, -.inf, -.inf, -.inf, -.inf, -.inf, 0, -.inf, -1, "
      "-.inf]\n"
      "    state_max: [.inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, 50, .inf, 1, .inf]\n"
      "expect:\n  states: [{variable: tau_x, max: 5}]\n",
      "w.yaml");
  EXPECT_EQ(w.spec.controller.mpc.Q.size(), 12);
  EXPECT_EQ(w.spec.controller.mpc.state_max[8], 50.0);
}

TEST(LoadWorld, UnderactuatedMpcBoundsMayBeOmitted) {
  const LoadedWorld w = LoadWorldString(
      "controller: {kind: mpc, mpc: {model: 3d, Q: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1],"
      " R: [1, 1, 1], S: [1, 1, 1]}}\n",
      "w.yaml");
  EXPECT_EQ(w.spec.controller.mpc.input_min.size(), 0);
  EXPECT_EQ(w.spec.controller.mpc.state_max.size(), 0);
}

TEST(LoadWorld, TrackingMpcNeedsInputBounds) {
  try {
    LoadWorldString(
        "vehicle: {actuation: {kind: fully_actuated}}\n"
        "controller: {kind: mpc, mpc: {model: tracking_6dof, Q: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, "
        "1], R: [1, 1, 1, 1, 1, 1], S: [1, 1, 1, 1, 1, 1]}}\n",
        "w.yaml");
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_EQ(e.key_path(), "controller.mpc.input_min");
    EXPECT_NE(std::string(e.what()).find("expected a list of 6 numbers"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace auvsim
