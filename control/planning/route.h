#pragma once
// A route: the planner's smoothed path as a dense polyline of level vehicle poses (NED CB
// position and heading), with arc length along it. Guidance (control/mpc/guidance.h) aims at
// points along it; the run folder records it as route.csv (engine/record/run_schema.h).

#include <vector>

#include "engine/common/types.h"

// Project() reports an infinite distance for an empty route.

namespace auvsim {

struct RoutePose {
  Vec3 position = Vec3::Zero();
  double heading = 0.0;  // rad, yaw of the path's tangent (NED, from north)
};

class Route {
 public:
  Route() = default;
  explicit Route(std::vector<RoutePose> poses);

  bool empty() const { return poses_.empty(); }
  const std::vector<RoutePose>& poses() const { return poses_; }
  double length() const { return arc_.empty() ? 0.0 : arc_.back(); }
  // Arc length at poses()[i].
  double ArcAt(size_t i) const { return arc_[i]; }
  // The index of the first pose at arc length >= s (poses().size() when none is).
  size_t FirstPoseFrom(double s) const;

  // The arc length of the route point nearest `p` among the segments that overlap
  // [from, from + window]; `distance` (if given) receives the distance to it.
  double Project(const Vec3& p, double from, double window, double* distance = nullptr) const;
  // The position at arc length `s`, clamped to the route's ends.
  Vec3 PositionAt(double s) const;

 private:
  std::vector<RoutePose> poses_;
  std::vector<double> arc_;
};

}  // namespace auvsim
