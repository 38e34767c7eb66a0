#pragma once
// What every room sees of an obstacle at one instant: its kind, its current pose and velocity.
// The run loop owns the motion (engine/world/obstacle_motion.h) and hands these out.

#include <vector>

#include "engine/common/types.h"

namespace auvsim {

enum class ObstacleKind { kEllipsoid, kCylinder, kMesh };

struct ObstacleState {
  int id = 0;  // index in WorldSpec::obstacles
  ObstacleKind kind = ObstacleKind::kEllipsoid;
  Vec3 position = Vec3::Zero();         // now: ellipsoid/cylinder centre, mesh frame origin
  Vec3 velocity = Vec3::Zero();         // NED velocity now (zero when not moving)
  Vec3 motion_velocity = Vec3::Zero();  // velocity it moves with once triggered
  bool moving = false;
  bool finished = false;  // has stopped for good ("passed" rule)
};

using ObstacleStates = std::vector<ObstacleState>;

}  // namespace auvsim
