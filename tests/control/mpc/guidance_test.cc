#include "control/mpc/guidance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "control/mpc/mpc_config.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

World Compile(const std::string& yaml) { return CompileWorld(LoadWorldString(yaml, "w.yaml")); }

TEST(UnwrapAngle, StaysWithinPiOfTheNearAngle) {
  EXPECT_NEAR(UnwrapAngle(-3.0, 3.0), 2 * M_PI - 3.0, 1e-12);
  EXPECT_NEAR(UnwrapAngle(0.5, 0.4), 0.5, 1e-12);
  EXPECT_NEAR(UnwrapAngle(0.1, 4 * M_PI), 4 * M_PI + 0.1, 1e-12);
}

TEST(Guidance, HorizontalLineOfSightToTheGoal) {
  const World world = Compile(
      "mission: {goal: {position: [10, 10, 2]}}\n"
      "controller:\n  kind: mpc\n  mpc:\n    model: horizontal\n    horizon: 4\n"
      "    Q: [1, 1, 1, 1, 1, 1]\n    R: [1, 1]\n    S: [1, 1]\n");
  const MpcConfig config = MpcConfigFromSpec(world.spec, {});
  VehicleState s;
  s.position << 0, 0, 2;
  const std::vector<Eigen::VectorXd> x_ref = Guidance(world, config).ReferenceStates(0.0, s, 0.0);
  ASSERT_EQ(x_ref.size(), 5u);
  for (const Eigen::VectorXd& r : x_ref) {  // [u v r x y psi]
    EXPECT_EQ(r, (Eigen::VectorXd(6) << 0, 0, 0, 10, 10, M_PI / 4).finished());
  }
}

TEST(Guidance, ThreeDimensionalPitchFollowsTheLineOfSightWithinItsBounds) {
  // The goal 10 m ahead and 10 m deeper: 45 degrees nose down, clamped to theta >= -0.3.
  const World world = Compile(
      "mission: {goal: {position: [10, 0, 12]}}\n"
      "controller:\n  kind: mpc\n  mpc:\n    model: 3d\n    horizon: 2\n"
      "    Q: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n    R: [1, 1, 1]\n    S: [1, 1, 1]\n"
      "    state_min: [-.inf, -.inf, -.inf, -.inf, -.inf, -.inf, -.inf, -.inf, -0.3, -.inf]\n"
      "    state_max: [.inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, 0.3, .inf]\n");
  const MpcConfig config = MpcConfigFromSpec(world.spec, {});
  VehicleState s;
  s.position << 0, 0, 2;
  const std::vector<Eigen::VectorXd> x_ref = Guidance(world, config).ReferenceStates(0.0, s, 0.2);
  for (const Eigen::VectorXd& r : x_ref) {  // [u v w q r x y z theta psi]
    EXPECT_EQ(r, (Eigen::VectorXd(10) << 0, 0, 0, 0, 0, 10, 0, 12, -0.3, 0).finished());
  }
}

TEST(Guidance, TrackingFollowsTheReferenceTrajectoryAlongTheHorizon) {
  const World world = Compile(
      "vehicle: {actuation: {kind: fully_actuated}}\n"
      "mission: {duration: 100, reference: {kind: spiral}}\n"
      "controller:\n  kind: mpc\n  period: 0.5\n  mpc:\n    model: tracking_6dof\n"
      "    horizon: 3\n    Q: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n"
      "    R: [1, 1, 1, 1, 1, 1]\n    S: [1, 1, 1, 1, 1, 1]\n"
      "    input_min: [-1, -1, -1, -1, -1, -1]\n    input_max: [1, 1, 1, 1, 1, 1]\n");
  ASSERT_TRUE(world.reference.active());
  const MpcConfig config = MpcConfigFromSpec(world.spec, {});
  const VehicleState s;
  const double t = 4.0;
  const std::vector<Eigen::VectorXd> x_ref = Guidance(world, config).ReferenceStates(t, s, 0.0);
  ASSERT_EQ(x_ref.size(), 4u);
  for (int k = 0; k <= 3; ++k) {  // [u v w p q r x y z phi theta psi]
    const double tk = t + 0.5 * k;
    const Vec3 v = world.reference.Velocity(tk);
    const Eigen::VectorXd& r = x_ref[k];
    EXPECT_DOUBLE_EQ(r[0], std::hypot(v.x(), v.y()));
    EXPECT_DOUBLE_EQ(r[2], v.z());
    EXPECT_EQ(Vec3(r.segment<3>(6)), world.reference.Position(tk));
    EXPECT_NEAR(std::remainder(r[11] - world.reference.Heading(tk), 2 * M_PI), 0.0, 1e-12);
    EXPECT_EQ(r[10], 0.0);  // the tracking model holds zero pitch
  }
}

}  // namespace
}  // namespace auvsim
