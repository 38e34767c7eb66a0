#pragma once
// Guidance: the reference state x_ref at every stage of the horizon, in the prediction model's
// state order (engine/spec/prediction_models.h). With a mission reference trajectory the stages
// follow it (position, surge speed, heave rate, heading); with a goal they take the line of sight
// from the vehicle now to the goal (position = goal, heading and, for models that follow it,
// pitch clamped to the state bounds); otherwise the vehicle's position. Every other entry is 0.
// A route planner plugs in here.

#include <vector>

#include <Eigen/Core>

#include "engine/common/types.h"
#include "engine/spec/prediction_models.h"

namespace auvsim {

struct World;
struct MpcConfig;

// `angle` shifted by a multiple of 2 pi to lie within pi of `near` (continuous yaw).
double UnwrapAngle(double angle, double near);

class Guidance {
 public:
  // `config` supplies the horizon and the pitch bounds.
  Guidance(const World& world, const MpcConfig& config);
  // Stages 0..horizon at t + k * period; `yaw` is the measured yaw unwrapped continuously.
  std::vector<Eigen::VectorXd> ReferenceStates(double t, const VehicleState& s, double yaw) const;

 private:
  const World& world_;
  const PredictionModelInfo& model_;
  int horizon_;
  double period_;
  double pitch_min_ = 0.0, pitch_max_ = 0.0;
  // Model-state indices of the entries guidance sets (-1 where the model has none).
  int surge_, heave_, pitch_, yaw_;
  std::vector<int> position_;
};

}  // namespace auvsim
