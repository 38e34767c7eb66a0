#pragma once
// The route planner's state space (route_planner.h): OMPL's Dubins curves (SE(2)) times the depth
// z, weights 1 and 1, whose distance remembers the pairs it measured recently; and the one
// reading and writing of its states as poses.
//
// Why the memo: RRT* measures the same pairs twice. Its neighbour query (DubinsNearestNeighbors)
// measures each neighbour to the new state, and right after RRT* asks the cost of each of those
// motions (PathLengthOptimizationObjective: the same distance); the extension step likewise
// measures the nearest state to the sample again. A Dubins distance is six candidate curves'
// worth of sincos and atan2, the largest cost of a plan after the hull clearance. The memo is
// keyed by the two states' values, bit for bit, so a hit returns exactly what
// CompoundStateSpace::distance would compute for them, wherever the states live and however they
// were reused.

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <memory>

#include "control/planning/bit_keyed_memo.h"

namespace auvsim {

struct DubinsDepthPose {
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
};

// States are Dubins (SE(2)) x R (z), components 0 and 1 of a compound state.
inline DubinsDepthPose DecodeDubinsDepth(const ompl::base::State* state) {
  const auto* compound = state->as<ompl::base::CompoundState>();
  const auto* se2 = compound->as<ompl::base::SE2StateSpace::StateType>(0);
  return {se2->getX(), se2->getY(),
          compound->as<ompl::base::RealVectorStateSpace::StateType>(1)->values[0], se2->getYaw()};
}

inline void EncodeDubinsDepth(const DubinsDepthPose& p, ompl::base::State* state) {
  auto* compound = state->as<ompl::base::CompoundState>();
  auto* se2 = compound->as<ompl::base::SE2StateSpace::StateType>(0);
  se2->setXY(p.x, p.y);
  se2->setYaw(p.yaw);
  compound->as<ompl::base::RealVectorStateSpace::StateType>(1)->values[0] = p.z;
}

class DubinsDepthSpace : public ompl::base::CompoundStateSpace {
 public:
  DubinsDepthSpace(const std::shared_ptr<ompl::base::DubinsStateSpace>& dubins,
                   const std::shared_ptr<ompl::base::RealVectorStateSpace>& depth) {
    addSubspace(dubins, 1.0);
    addSubspace(depth, 1.0);
    lock();
  }

  // Not thread-safe (the memo is shared scratch): a plan's search runs on one thread.
  double distance(const ompl::base::State* from, const ompl::base::State* to) const override {
    const DubinsDepthPose a = DecodeDubinsDepth(from), b = DecodeDubinsDepth(to);
    return memo_.Get({a.x, a.y, a.yaw, a.z, b.x, b.y, b.yaw, b.z},
                     [&] { return ompl::base::CompoundStateSpace::distance(from, to); });
  }

 private:
  // A neighbour query measures up to a few hundred pairs.
  mutable BitKeyedMemo<8, double, 11> memo_;
};

}  // namespace auvsim
