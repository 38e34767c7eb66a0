#pragma once
// Which obstacles the MPC constrains at a solve (paper §3.2).
//  "nearest": an obstacle closer than `dir` has priority (the one already observed if it is
//             still that close, else the nearest such); otherwise the nearest obstacle whose
//             bearing lies within (-angle, angle) of the heading. At most one obstacle.
//  "all":     every obstacle within `range`, nearest first, at most max_obstacles.
// Distances are centre distances (horizontal for vertical cylinders, 3-D otherwise).

#include <vector>

#include "engine/common/types.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

struct SelectionCandidate {
  int id = 0;  // obstacle index in the world
  Vec3 center = Vec3::Zero();
  bool planar = false;  // measure the distance in the horizontal plane
};

class ObstacleSelector {
 public:
  explicit ObstacleSelector(const ObstacleSelectionSpec& spec) : spec_(spec) {}

  // Number of constraint slots the selection can fill.
  int MaxSelected() const { return spec_.mode == "nearest" ? 1 : spec_.max_obstacles; }

  // Returns the chosen obstacle ids, nearest first. `heading` is the yaw (rad).
  std::vector<int> Select(const Vec3& position, double heading,
                          const std::vector<SelectionCandidate>& candidates);

 private:
  ObstacleSelectionSpec spec_;
  int observed_ = -1;  // the obstacle "nearest" observed at the previous call
};

}  // namespace auvsim
