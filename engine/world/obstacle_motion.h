#pragma once
// Moving obstacles (paper §4.3): an obstacle with a motion velocity starts moving once the
// vehicle comes within its trigger distance and, with stop rule "passed", stops for good once
// the vehicle has passed it (the obstacle lies behind the vehicle's heading).

#include "engine/spec/world_spec.h"
#include "engine/world/obstacle_state.h"

namespace auvsim {

class ObstacleMotion {
 public:
  explicit ObstacleMotion(const WorldSpec& spec);

  const ObstacleStates& states() const { return states_; }
  bool any_motion() const { return any_motion_; }
  // Advances every obstacle by dt given the vehicle's state at the start of the interval.
  void Advance(double dt, const VehicleState& vehicle);

 private:
  std::vector<MotionSpec> motions_;
  ObstacleStates states_;
  bool any_motion_ = false;
};

}  // namespace auvsim
