#pragma once
// Stern-plane depth/pitch hold for controllers whose model does not command the stern planes
// (the horizontal MPC): the plant's heave-pitch dynamics are open-loop unstable (Munk moment),
// so the depth must be held actively.
//   theta_d = clamp(k_z (z - z_d), +-theta_max)      (too deep -> nose up)
//   delta_s = k_theta (theta - theta_d) + k_q q       (+delta_s pitches the nose down)
// Gains give a pitch loop of about 2 rad/s, damping 0.7, at 1.5 m/s (fin moment 6.15 u^2,
// pitch inertia Iyy - Mqd = 8.33 kg m^2) and a depth time constant of about 3 s.

#include "engine/common/types.h"

namespace auvsim {

class DepthAutopilot {
 public:
  DepthAutopilot(double depth, double stern_min, double stern_max)
      : depth_(depth), stern_min_(stern_min), stern_max_(stern_max) {}
  double SternPlane(const VehicleState& state) const;
  double depth() const { return depth_; }

 private:
  static constexpr double kDepthGain = 0.2;      // rad / m
  static constexpr double kMaxPitch = 0.35;      // rad
  static constexpr double kPitchGain = 2.0;      // rad / rad
  static constexpr double kPitchRateGain = 1.5;  // rad / (rad/s)
  double depth_;
  double stern_min_, stern_max_;
};

}  // namespace auvsim
