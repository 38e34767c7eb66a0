#include "control/mpc/guidance.h"

#include <algorithm>
#include <cmath>

#include "control/mpc/mpc_problem.h"
#include "control/planning/route_follower.h"
#include "engine/world/world.h"

namespace auvsim {

double UnwrapAngle(double angle, double near) {
  return near + std::remainder(angle - near, 2 * M_PI);
}

Guidance::Guidance(const World& world, const MpcConfig& config)
    : world_(world),
      model_(InfoOf(world.spec.controller.mpc.model)),
      horizon_(config.horizon),
      period_(world.spec.controller.period),
      surge_(model_.StateIndex("u")),
      heave_(model_.StateIndex("w")),
      pitch_(model_.follows_line_of_sight_pitch ? model_.StateIndex("theta") : -1),
      yaw_(model_.StateIndex("psi")),
      position_(model_.PositionIndices()) {
  if (pitch_ >= 0) {
    pitch_min_ = config.state_min[pitch_];
    pitch_max_ = config.state_max[pitch_];
  }
  if (world.spec.mission.planner.kind != "none") {
    const int r = model_.StateIndex("r");
    const double yaw_rate_bound =
        r >= 0 ? std::min(std::abs(config.state_min[r]), std::abs(config.state_max[r])) : kInf;
    route_ = std::make_unique<RouteFollower>(world, position_.size() > 2, yaw_rate_bound);
  }
}

Guidance::~Guidance() = default;

void Guidance::Update(const ControlRequest& request, double yaw, ControlResult* result) {
  if (route_) route_->Update(request, yaw, result);
}

void Guidance::ReportMetrics(std::map<std::string, std::map<std::string, double>>* metrics) const {
  if (route_) route_->ReportMetrics(metrics);
}

std::vector<std::string> Guidance::DrainLog() {
  return route_ ? route_->DrainLog() : std::vector<std::string>{};
}

std::vector<Eigen::VectorXd> Guidance::ReferenceStates(double t, const VehicleState& s,
                                                       double yaw) const {
  const Reference& ref = world_.reference;
  const bool tracking = ref.active();
  const bool routed = route_ && !route_->route().empty();
  const double speed = std::max(s.nu[0], kMinRouteSpeed);
  std::vector<Eigen::VectorXd> x_ref(horizon_ + 1, Eigen::VectorXd::Zero(model_.states()));
  double heading = yaw;
  for (int k = 0; k <= horizon_; ++k) {
    const double tk = t + k * period_;
    Vec3 pos = s.position;
    Vec3 vel = Vec3::Zero();
    double pitch = 0.0;
    if (tracking) {
      pos = ref.Position(tk);
      vel = ref.Velocity(tk);
      heading = UnwrapAngle(ref.Heading(tk), heading);
    } else if (world_.spec.mission.goal) {
      // Line of sight from the vehicle now to the goal, or to the route point of this stage:
      // heading and (3-D) pitch.
      pos = routed ? route_->Target(k * period_ * speed) : world_.spec.mission.goal->position;
      const Vec3 d = pos - s.position;
      const double horizontal = std::hypot(d.x(), d.y());
      if (horizontal > 1e-6) heading = UnwrapAngle(std::atan2(d.y(), d.x()), yaw);
      pitch = std::atan2(-d.z(), std::max(horizontal, 1e-6));
    }
    Eigen::VectorXd& r = x_ref[k];
    r[surge_] = std::hypot(vel.x(), vel.y());
    if (heave_ >= 0) r[heave_] = vel.z();
    for (size_t i = 0; i < position_.size(); ++i) r[position_[i]] = pos[static_cast<int>(i)];
    if (pitch_ >= 0) r[pitch_] = std::clamp(pitch, pitch_min_, pitch_max_);
    r[yaw_] = heading;
  }
  return x_ref;
}

}  // namespace auvsim
