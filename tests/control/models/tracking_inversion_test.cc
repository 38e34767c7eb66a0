#include "control/models/tracking_inversion.h"

#include <gtest/gtest.h>

#include "control/models/model_coefficients.h"
#include "engine/spec/world_spec.h"

namespace auvsim {
namespace {

WorldSpec FullyActuated() {
  WorldSpec spec;
  spec.vehicle.actuation.kind = "fully_actuated";
  spec.vehicle.actuation.tau_min = Vec6::Constant(-1e4);
  spec.vehicle.actuation.tau_max = Vec6::Constant(1e4);
  return spec;
}

VehicleState Moving() {
  VehicleState s;
  s.nu << 1.4, 0.1, -0.05, 0.02, -0.03, 0.08;
  s.euler << 0.05, -0.1, 0.7;
  s.position << 3, -2, 5;
  return s;
}

// The acceleration the controller's nominal model predicts under `tau` (no current).
Vec6 ModelAcceleration(const WorldSpec& spec, const VehicleState& s, const Vec6& tau) {
  const Remus100Model model(NominalCoefficients(spec), spec.environment.water_density,
                            spec.vehicle.actuation.propeller_torque);
  ActuatorValues actuators;
  actuators.tau = tau;
  return model.Accelerations(s.nu, s.euler, Vec3::Zero(), actuators);
}

TEST(TrackingInversion, UnclampedForceProducesTheCommandedAcceleration) {
  const WorldSpec spec = FullyActuated();
  const TrackingInversion inversion(spec);
  const VehicleState s = Moving();
  Vec6 wanted;
  wanted << 0.2, -0.1, 0.05, 0.3, -0.2, 0.1;
  const Eigen::VectorXd tau = inversion.Command(wanted, s);
  ASSERT_EQ(tau.size(), 6);
  const Vec6 achieved = ModelAcceleration(spec, s, tau);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(achieved[i], wanted[i], 1e-9) << i;
}

TEST(TrackingInversion, ZeroAccelerationHoldsTheVelocity) {
  const WorldSpec spec = FullyActuated();
  const VehicleState s = Moving();
  const Eigen::VectorXd tau = TrackingInversion(spec).Command(Vec6::Zero(), s);
  EXPECT_LT(ModelAcceleration(spec, s, tau).norm(), 1e-9);
  EXPECT_GT(tau.norm(), 1.0);  // the drag at 1.4 m/s must be countered
}

TEST(TrackingInversion, ForceIsClampedToTheActuationLimits) {
  WorldSpec spec = FullyActuated();
  spec.vehicle.actuation.tau_min = Vec6::Constant(-5.0);
  spec.vehicle.actuation.tau_max = Vec6::Constant(5.0);
  const VehicleState s = Moving();
  Vec6 wanted;
  wanted << 10, -10, 0, 0, 0, 0;  // far beyond 5 N on surge and sway
  const Eigen::VectorXd tau = TrackingInversion(spec).Command(wanted, s);
  EXPECT_DOUBLE_EQ(tau[0], 5.0);
  EXPECT_DOUBLE_EQ(tau[1], -5.0);
  EXPECT_TRUE((tau.array() >= -5.0).all() && (tau.array() <= 5.0).all());
}

}  // namespace
}  // namespace auvsim
