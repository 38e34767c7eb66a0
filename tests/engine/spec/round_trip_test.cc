// WriteWorldYaml -> LoadWorldString gives back the same spec, bit for bit.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

TEST(RoundTrip, DefaultWorldWritesEveryKeyAndReadsBack) {
  const LoadedWorld first = LoadWorldString("{}", "defaults.yaml");
  const std::string text = WriteWorldYaml(first.spec);
  for (const char* key :
       {"vehicle:", "coefficients:", "Xuu:", "tau_max:", "environment:", "seabed_depth: .inf",
        "obstacles: []", "goal: null", "ipopt:", "render:"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key << "\n" << text;
  }
  const LoadedWorld second = LoadWorldString(text, "resolved.yaml");
  EXPECT_EQ(WriteWorldYaml(second.spec), text);
}

WorldSpec RichWorld() {
  WorldSpec w;
  w.name = "rich \"quoted\" name\twith tab";
  w.vehicle.coefficients.Xuu = 0.1 + 0.2;  // not exactly representable as a short decimal
  w.vehicle.coefficients.Nrr = -1.0 / 3.0;
  w.vehicle.initial.x = 5e-324;  // smallest denormal
  w.vehicle.initial.y = -0.0;
  w.vehicle.initial.z = 123.45678901234567;
  // The largest double, where the loader's physical envelope allows it.
  w.environment.seabed_depth = 1.7976931348623157e308;
  w.vehicle.actuation.rudder.rate = 0.5;
  w.environment.current.velocity = Vec3(0.1, -0.2, 1e-17);
  EllipsoidSpec e;
  e.position = Vec3(20, 1, 5);
  e.radii = Vec3(2, 3, 4);
  e.motion.velocity = Vec3(0, -0.3, 0);
  e.motion.trigger_distance = 7.5;
  CylinderSpec c;
  c.position = Vec3(40, -3, 5);
  c.radii = Eigen::Vector2d(1.5, 2.5);
  c.height = 12;
  c.motion.stop = "never";
  MeshSpec m;
  m.file = "meshes/rock.obj";
  m.position = Vec3(60, 0, 8);
  m.orientation = Vec3(0.1, 0.2, 0.3);
  m.scale = Vec3(2, 2, 1);
  w.obstacles = {e, c, m};
  w.mission.goal = GoalSpec{Vec3(80, 0, 5), 2.0};
  w.mission.reference.kind = "waypoints";
  w.mission.reference.points = {Vec3(0, 0, 5), Vec3(30, 10, 5), Vec3(80, 0, 5)};
  w.controller.kind = "mpc";
  w.controller.mpc.Q = Eigen::VectorXd::Constant(6, 1.0);
  w.controller.mpc.R = Eigen::VectorXd::Constant(2, 0.1);
  w.controller.mpc.S = Eigen::VectorXd::Constant(2, 0.01);
  w.controller.mpc.input_min = Eigen::Vector2d(0, -0.2);
  w.controller.mpc.input_max = Eigen::Vector2d(9, 0.2);
  w.controller.mpc.state_min = Eigen::VectorXd::Constant(6, -kInf);
  w.controller.mpc.state_max = Eigen::VectorXd::Constant(6, kInf);
  w.controller.mpc.state_max[0] = 2.5;
  ScheduleStep step;
  step.t = 1.5;
  step.inputs = Eigen::Vector3d(1, 2, 3);
  w.controller.schedule = {step};
  w.noise.seed = 4294967295u;
  w.expect.collisions = 0;
  w.expect.goal_reached = true;
  w.expect.max_tracking_error_m = 0.75;
  w.expect.min_clearance_m = -0.5;
  StateExpectationSpec s;
  s.variable = "u";
  s.stat = "final";
  s.from = 10;
  s.min = 1.2;
  w.expect.states = {s};
  w.render.camera = "fixed";
  return w;
}

TEST(RoundTrip, RichWorldIsBitIdentical) {
  const WorldSpec original = RichWorld();
  const std::string text = WriteWorldYaml(original);
  const LoadedWorld loaded = LoadWorldString(text, "rich.yaml");
  EXPECT_EQ(WriteWorldYaml(loaded.spec), text);

  const WorldSpec& w = loaded.spec;
  EXPECT_EQ(w.name, original.name);
  EXPECT_EQ(w.vehicle.coefficients.Xuu, 0.1 + 0.2);
  EXPECT_EQ(w.vehicle.coefficients.Nrr, -1.0 / 3.0);
  EXPECT_EQ(w.vehicle.initial.x, 5e-324);
  EXPECT_TRUE(std::signbit(w.vehicle.initial.y));
  EXPECT_EQ(w.vehicle.initial.z, 123.45678901234567);
  EXPECT_EQ(w.environment.seabed_depth, 1.7976931348623157e308);
  ASSERT_EQ(w.obstacles.size(), 3u);
  ASSERT_TRUE(std::holds_alternative<EllipsoidSpec>(w.obstacles[0]));
  ASSERT_TRUE(std::holds_alternative<CylinderSpec>(w.obstacles[1]));
  ASSERT_TRUE(std::holds_alternative<MeshSpec>(w.obstacles[2]));
  EXPECT_EQ(std::get<EllipsoidSpec>(w.obstacles[0]).motion.trigger_distance, 7.5);
  EXPECT_EQ(std::get<CylinderSpec>(w.obstacles[1]).radii, Eigen::Vector2d(1.5, 2.5));
  EXPECT_EQ(std::get<CylinderSpec>(w.obstacles[1]).motion.stop, "never");
  EXPECT_EQ(std::get<MeshSpec>(w.obstacles[2]).file, "meshes/rock.obj");
  ASSERT_TRUE(w.mission.goal.has_value());
  EXPECT_EQ(w.mission.goal->tolerance, 2.0);
  EXPECT_EQ(w.mission.reference.points.size(), 3u);
  EXPECT_EQ(w.controller.mpc.state_min[3], -kInf);
  EXPECT_EQ(w.controller.mpc.state_max[0], 2.5);
  EXPECT_EQ(w.controller.schedule.at(0).inputs, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(w.noise.seed, 4294967295u);
  EXPECT_EQ(w.expect.collisions, 0);
  EXPECT_EQ(w.expect.goal_reached, true);
  EXPECT_EQ(w.expect.min_clearance_m, -0.5);
  EXPECT_FALSE(w.expect.max_mpc_failures.has_value());
  EXPECT_EQ(w.expect.states.at(0).to, kInf);
  EXPECT_EQ(w.expect.states.at(0).stat, "final");
}

TEST(RoundTrip, IncludesAreRecordedAsACommentNotReincluded) {
  WorldSpec w;
  w.include = {"base/remus.yaml"};
  const std::string text = WriteWorldYaml(w);
  EXPECT_NE(text.find("# Merged from the includes: \"base/remus.yaml\""), std::string::npos);
  EXPECT_NE(text.find("include: []"), std::string::npos);
  EXPECT_NO_THROW(LoadWorldString(text, "resolved.yaml", {}, "/nonexistent"));
}

}  // namespace
}  // namespace auvsim
