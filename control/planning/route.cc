#include "control/planning/route.h"

#include <algorithm>
#include <limits>

namespace auvsim {
namespace {
constexpr double kNoPoint = std::numeric_limits<double>::infinity();
}  // namespace

Route::Route(std::vector<RoutePose> poses) : poses_(std::move(poses)) {
  arc_.reserve(poses_.size());
  double s = 0.0;
  for (size_t i = 0; i < poses_.size(); ++i) {
    if (i > 0) s += (poses_[i].position - poses_[i - 1].position).norm();
    arc_.push_back(s);
  }
}

double Route::Project(const Vec3& p, double from, double window, double* distance) const {
  if (poses_.empty()) {
    if (distance != nullptr) *distance = kNoPoint;
    return 0.0;
  }
  double best_s = 0.0, best_d = kNoPoint;
  if (poses_.size() == 1) {
    best_d = (p - poses_[0].position).norm();
  }
  from = std::clamp(from, 0.0, length());
  const double to = from + window;
  // The first segment reaching `from` ends at the first pose at or beyond it.
  for (size_t i = std::max<size_t>(FirstPoseFrom(from), 1) - 1; i + 1 < poses_.size(); ++i) {
    if (arc_[i] > to) break;
    const Vec3& a = poses_[i].position;
    const Vec3 ab = poses_[i + 1].position - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + t * ab - p).norm();
    if (d < best_d) {
      best_d = d;
      best_s = arc_[i] + t * (arc_[i + 1] - arc_[i]);
    }
  }
  if (distance != nullptr) *distance = best_d;
  return best_s;
}

size_t Route::FirstPoseFrom(double s) const {
  return static_cast<size_t>(std::lower_bound(arc_.begin(), arc_.end(), s) - arc_.begin());
}

Vec3 Route::PositionAt(double s) const {
  if (poses_.empty()) return Vec3::Zero();
  if (s <= 0.0) return poses_.front().position;
  if (s >= arc_.back()) return poses_.back().position;
  const size_t i =
      static_cast<size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin());
  const double span = arc_[i] - arc_[i - 1];
  const double t = span > 0.0 ? (s - arc_[i - 1]) / span : 0.0;
  return poses_[i - 1].position + t * (poses_[i].position - poses_[i - 1].position);
}

}  // namespace auvsim
