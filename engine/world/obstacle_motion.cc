#include "engine/world/obstacle_motion.h"

#include <cmath>

namespace auvsim {
namespace {

struct InitialPose {
  ObstacleKind kind;
  Vec3 position;
  MotionSpec motion;
};

InitialPose PoseOf(const ObstacleSpec& obstacle) {
  constexpr ObstacleKind kKinds[] = {ObstacleKind::kEllipsoid, ObstacleKind::kCylinder,
                                     ObstacleKind::kMesh};
  return std::visit(
      [&](const auto& o) {
        return InitialPose{kKinds[obstacle.index()], o.position, o.motion};
      },
      obstacle);
}

}  // namespace

ObstacleMotion::ObstacleMotion(const WorldSpec& spec) {
  for (size_t i = 0; i < spec.obstacles.size(); ++i) {
    const InitialPose pose = PoseOf(spec.obstacles[i]);
    ObstacleState state;
    state.id = static_cast<int>(i);
    state.kind = pose.kind;
    state.position = pose.position;
    state.motion_velocity = pose.motion.velocity;
    const bool has_motion = pose.motion.velocity.squaredNorm() > 0.0;
    any_motion_ = any_motion_ || has_motion;
    state.moving = has_motion && pose.motion.trigger_distance == 0.0;
    state.velocity = state.moving ? pose.motion.velocity : Vec3::Zero();
    states_.push_back(state);
    motions_.push_back(pose.motion);
  }
}

void ObstacleMotion::Advance(double dt, const VehicleState& vehicle) {
  if (!any_motion_) return;
  const double psi = vehicle.euler.z();
  const double theta = vehicle.euler.y();
  const Vec3 heading(std::cos(theta) * std::cos(psi), std::cos(theta) * std::sin(psi),
                     -std::sin(theta));
  for (size_t i = 0; i < states_.size(); ++i) {
    ObstacleState& s = states_[i];
    const MotionSpec& m = motions_[i];
    if (s.finished || s.motion_velocity.squaredNorm() == 0.0) continue;
    const Vec3 to_obstacle = s.position - vehicle.position;
    if (!s.moving && to_obstacle.norm() < m.trigger_distance) s.moving = true;
    if (s.moving && m.stop == "passed" && to_obstacle.dot(heading) < 0.0) {
      s.moving = false;
      s.finished = true;
    }
    s.velocity = s.moving ? s.motion_velocity : Vec3::Zero();
    s.position += s.velocity * dt;
  }
}

}  // namespace auvsim
