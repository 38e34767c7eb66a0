#pragma once
// The overlay's attitude indicator: an artificial horizon as the vehicle sees it (tilted by
// roll, shifted by pitch, with a pitch ladder) behind a fixed vehicle symbol, plus heading,
// pitch and roll in degrees beside it. The chase camera follows heading only, so this is where
// roll and pitch read exactly.

#include <Eigen/Core>
#include <numbers>
#include <vector>

#include "engine/common/types.h"
#include "render/scene.h"

namespace auvsim {

struct AttitudeIndicator {
  std::vector<OverlayLine> lines;
  std::vector<OverlayText> labels;
};

// Pitch shown at the rim: a horizon further away is pinned just inside it.
inline constexpr double kAttitudeFullScalePitch = std::numbers::pi / 6.0;  // 30 degrees

// `euler` = (roll, pitch, yaw) in rad (NED, pitch up and starboard down positive); `centre` and
// `radius` in overlay font units (origin top-left, y down).
AttitudeIndicator MakeAttitudeIndicator(const Vec3& euler, const Eigen::Vector2d& centre,
                                        double radius);

}  // namespace auvsim
