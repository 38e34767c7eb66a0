#include "control/obstacles/selection.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace auvsim {
namespace {

double Distance(const Vec3& position, const SelectionCandidate& c) {
  Vec3 d = c.center - position;
  if (c.planar) d.z() = 0.0;
  return d.norm();
}

double WrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

std::vector<int> ObstacleSelector::Select(const Vec3& position, double heading,
                                          const std::vector<SelectionCandidate>& candidates) {
  std::vector<std::pair<double, int>> by_distance;
  for (const SelectionCandidate& c : candidates)
    by_distance.push_back({Distance(position, c), c.id});
  std::sort(by_distance.begin(), by_distance.end());

  std::vector<int> chosen;
  if (spec_.mode == "all") {
    for (const auto& [d, id] : by_distance) {
      if (d > spec_.range || static_cast<int>(chosen.size()) >= spec_.max_obstacles) break;
      chosen.push_back(id);
    }
    return chosen;
  }

  int pick = -1;
  for (const auto& [d, id] : by_distance) {  // priority: closer than dir
    if (d >= spec_.dir) break;
    if (pick < 0 || id == observed_) pick = id;
  }
  if (pick < 0) {
    for (size_t i = 0; i < candidates.size() && pick < 0; ++i) {
      const int id = by_distance[i].second;
      const auto it = std::find_if(candidates.begin(), candidates.end(),
                                   [id](const SelectionCandidate& c) { return c.id == id; });
      const Vec3 d = it->center - position;
      const double bearing = std::atan2(d.y(), d.x());
      if (std::abs(WrapAngle(bearing - heading)) < spec_.angle &&
          by_distance[i].first <= spec_.range) {
        pick = id;
      }
    }
  }
  observed_ = pick;
  if (pick >= 0) chosen.push_back(pick);
  return chosen;
}

}  // namespace auvsim
