#include "engine/sim/clearance_scheduler.h"

#include <algorithm>
#include <cmath>

namespace auvsim {
namespace {

double MaxObstacleSpeed(const WorldSpec& spec) {
  double fastest = 0.0;
  for (const ObstacleSpec& obstacle : spec.obstacles) {
    std::visit([&](const auto& o) { fastest = std::max(fastest, o.motion.velocity.norm()); },
               obstacle);
  }
  return fastest;
}

VehicleState Interpolate(const VehicleState& a, const VehicleState& b, double f) {
  VehicleState s;
  s.position = a.position + f * (b.position - a.position);
  Vec3 delta = b.euler - a.euler;
  for (int i = 0; i < 3; ++i) delta[i] = std::remainder(delta[i], 2.0 * M_PI);
  s.euler = a.euler + f * delta;
  s.nu = a.nu + f * (b.nu - a.nu);
  return s;
}

}  // namespace

ClearanceScheduler::ClearanceScheduler(const World& world)
    : query_(world),
      active_(!world.spec.obstacles.empty() || std::isfinite(world.spec.environment.seabed_depth)),
      hull_reach_(query_.HullReach()),
      max_obstacle_speed_(MaxObstacleSpeed(world.spec)) {}

double ClearanceScheduler::SpeedBound(const VehicleState& s) const {
  return s.nu.head<3>().norm() + s.nu.tail<3>().norm() * hull_reach_ + max_obstacle_speed_;
}

double ClearanceScheduler::Measure(double t, const VehicleState& state,
                                   const ObstacleStates& obstacles) {
  if (!active_) return kInf;
  const ClearanceSample sample = query_.Measure(state, obstacles, t);
  Record(t, state, sample);
  budget_ = sample.clearance - kResolution;
  return sample.clearance;
}

void ClearanceScheduler::AfterSubstep(double t, double h, const VehicleState& before,
                                      const VehicleState& after, const ObstacleStates& obstacles) {
  if (!active_) return;
  const double travel = std::max(SpeedBound(before), SpeedBound(after)) * h;
  budget_ -= travel;
  if (budget_ > 0.0) return;
  // Near an obstacle: check at poses no more than kResolution of travel apart.
  const int pieces = std::max(1, static_cast<int>(std::ceil(travel / kResolution)));
  for (int i = 1; i <= pieces; ++i) {
    const double f = static_cast<double>(i) / pieces;
    const VehicleState pose = i == pieces ? after : Interpolate(before, after, f);
    const ClearanceSample sample = query_.Measure(pose, obstacles, t - h + f * h);
    Record(t - h + f * h, pose, sample);
    budget_ = sample.clearance - kResolution;
  }
}

void ClearanceScheduler::Record(double t, const VehicleState& state,
                                const ClearanceSample& sample) {
  ++checks_;
  const ClearanceEvent event{t, sample.obstacle, state.position};
  if (!min_clearance_ || sample.clearance < *min_clearance_) {
    min_clearance_ = sample.clearance;
    min_at_ = event;
  }
  const bool touching = sample.clearance <= 0.0;
  if (touching && !in_contact_) {
    ++collisions_;
    events_.push_back(event);
  }
  in_contact_ = touching;
}

void ClearanceScheduler::Report(RunMetrics* metrics) const {
  metrics->clearance_checks = checks_;
  metrics->collisions = collisions_;
  metrics->min_clearance_m = min_clearance_;
  metrics->min_clearance_at = min_at_;
  metrics->collision_events = events_;
}

}  // namespace auvsim
