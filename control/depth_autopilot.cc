#include "control/depth_autopilot.h"

#include <algorithm>

namespace auvsim {

double DepthAutopilot::SternPlane(const VehicleState& state) const {
  const double pitch_target =
      std::clamp(kDepthGain * (state.position.z() - depth_), -kMaxPitch, kMaxPitch);
  const double command =
      kPitchGain * (state.euler.y() - pitch_target) + kPitchRateGain * state.nu[4];
  return std::clamp(command, stern_min_, stern_max_);
}

}  // namespace auvsim
