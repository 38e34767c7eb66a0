#include "control/mpc/mpc_config.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

WorldSpec Load(const std::string& yaml) { return LoadWorldString(yaml, "w.yaml").spec; }

const char* const kHorizontal =
    "controller:\n  kind: mpc\n  mpc:\n    model: horizontal\n    horizon: 7\n"
    "    Q: [1, 2, 3, 4, 5, 6]\n    R: [0.1, 0.2]\n    S: [0.01, 0.02]\n    cbf_gamma: 0.5\n";

TEST(MpcConfigFromSpec, CopiesWeightsAndLayout) {
  const MpcConfig c = MpcConfigFromSpec(Load(kHorizontal), ObstacleLayout{3, {-0.5, 0.0, 0.5}});
  EXPECT_EQ(c.horizon, 7);
  EXPECT_EQ(c.Q, (Eigen::VectorXd(6) << 1, 2, 3, 4, 5, 6).finished());
  EXPECT_EQ(c.R, (Eigen::VectorXd(2) << 0.1, 0.2).finished());
  EXPECT_EQ(c.S, (Eigen::VectorXd(2) << 0.01, 0.02).finished());
  EXPECT_EQ(c.cbf_gamma, 0.5);
  EXPECT_EQ(c.obstacle_slots, 3);
  EXPECT_EQ(c.ball_offsets, (std::vector<double>{-0.5, 0.0, 0.5}));
}

TEST(MpcConfigFromSpec, EmptyStateBoundsAreUnconstrained) {
  const MpcConfig c = MpcConfigFromSpec(Load(kHorizontal), {});
  ASSERT_EQ(c.state_min.size(), 6);
  ASSERT_EQ(c.state_max.size(), 6);
  EXPECT_TRUE((c.state_min.array() == -kInf).all());
  EXPECT_TRUE((c.state_max.array() == kInf).all());
}

TEST(MpcConfigFromSpec, ActuatorCommandInputsStayInsideTheActuatorLimits) {
  // No MPC bounds: the actuator limits (thrust [0, 9], rudder +-0.2374).
  const MpcConfig limits = MpcConfigFromSpec(Load(kHorizontal), {});
  EXPECT_EQ(limits.input_min, (Eigen::VectorXd(2) << 0, -0.2374).finished());
  EXPECT_EQ(limits.input_max, (Eigen::VectorXd(2) << 9, 0.2374).finished());
  // MPC bounds narrower on one side, wider on the other: the intersection.
  const MpcConfig narrowed = MpcConfigFromSpec(
      Load(std::string(kHorizontal) + "    input_min: [1, -1]\n    input_max: [20, 0.1]\n"), {});
  EXPECT_EQ(narrowed.input_min, (Eigen::VectorXd(2) << 1, -0.2374).finished());
  EXPECT_EQ(narrowed.input_max, (Eigen::VectorXd(2) << 9, 0.1).finished());
}

TEST(MpcConfigFromSpec, AccelerationInputsTakeTheMpcBounds) {
  const MpcConfig c = MpcConfigFromSpec(
      Load("vehicle: {actuation: {kind: fully_actuated}}\n"
           "controller:\n  kind: mpc\n  mpc:\n    model: tracking_6dof\n"
           "    Q: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n    R: [1, 1, 1, 1, 1, 1]\n"
           "    S: [1, 1, 1, 1, 1, 1]\n    input_min: [-1, -2, -3, -4, -5, -6]\n"
           "    input_max: [1, 2, 3, 4, 5, 6]\n"),
      {});
  EXPECT_EQ(c.input_min, (Eigen::VectorXd(6) << -1, -2, -3, -4, -5, -6).finished());
  EXPECT_EQ(c.input_max, (Eigen::VectorXd(6) << 1, 2, 3, 4, 5, 6).finished());
}

}  // namespace
}  // namespace auvsim
