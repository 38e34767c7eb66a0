#pragma once
// Reference trajectories of the mission (spiral, sinusoid, waypoints) as functions of time.

#include "engine/common/types.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

class Reference {
 public:
  Reference() = default;
  explicit Reference(const ReferenceSpec& spec);

  bool active() const { return spec_.kind != "none"; }
  Vec3 Position(double t) const;
  Vec3 Velocity(double t) const;
  // Yaw of the reference velocity (atan2(vy, vx)); 0 where the velocity vanishes.
  double Heading(double t) const;

 private:
  ReferenceSpec spec_;
  std::vector<double> leg_start_times_;  // waypoints: time each leg starts
};

}  // namespace auvsim
