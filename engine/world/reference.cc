#include "engine/world/reference.h"

#include <cmath>

namespace auvsim {

Reference::Reference(const ReferenceSpec& spec) : spec_(spec) {
  if (spec_.kind != "waypoints") return;
  double t = 0.0;
  leg_start_times_.push_back(t);
  for (size_t i = 1; i < spec_.points.size(); ++i) {
    t += (spec_.points[i] - spec_.points[i - 1]).norm() / spec_.speed;
    leg_start_times_.push_back(t);
  }
}

Vec3 Reference::Position(double t) const {
  const ReferenceSpec& s = spec_;
  if (s.kind == "spiral") {
    const double a = s.omega * t + s.phase;
    return {s.radius * std::cos(a), s.radius * std::sin(a), s.z0 + s.climb * t};
  }
  if (s.kind == "sinusoid") {
    return {s.amplitude * std::cos(s.omega * t), s.vy * t, s.z0 + s.vz * t};
  }
  if (s.kind == "waypoints" && !s.points.empty()) {
    if (t <= 0.0 || s.points.size() == 1) return s.points.front();
    for (size_t i = 1; i < s.points.size(); ++i) {
      if (t < leg_start_times_[i]) {
        const double leg = leg_start_times_[i] - leg_start_times_[i - 1];
        const double f = leg > 0.0 ? (t - leg_start_times_[i - 1]) / leg : 1.0;
        return s.points[i - 1] + f * (s.points[i] - s.points[i - 1]);
      }
    }
    return s.points.back();
  }
  return Vec3::Zero();
}

Vec3 Reference::Velocity(double t) const {
  const ReferenceSpec& s = spec_;
  if (s.kind == "spiral") {
    const double a = s.omega * t + s.phase;
    return {-s.radius * s.omega * std::sin(a), s.radius * s.omega * std::cos(a), s.climb};
  }
  if (s.kind == "sinusoid") {
    return {-s.amplitude * s.omega * std::sin(s.omega * t), s.vy, s.vz};
  }
  if (s.kind == "waypoints" && s.points.size() > 1) {
    for (size_t i = 1; i < s.points.size(); ++i) {
      if (t >= leg_start_times_[i - 1] && t < leg_start_times_[i]) {
        return (s.points[i] - s.points[i - 1]).normalized() * s.speed;
      }
    }
  }
  return Vec3::Zero();
}

double Reference::Heading(double t) const {
  const Vec3 v = Velocity(t);
  if (std::hypot(v.x(), v.y()) < 1e-12) return 0.0;
  return std::atan2(v.y(), v.x());
}

}  // namespace auvsim
