#pragma once
// The route planner's state space (route_planner.h): OMPL's Dubins curves (SE(2)) times the depth
// z, weights 1 and 1, whose distance remembers the pairs it measured recently.
//
// Why: RRT* measures the same pairs twice. Its neighbour query (DubinsNearestNeighbors) measures
// each neighbour to the new state, and right after RRT* asks the cost of each of those motions
// (PathLengthOptimizationObjective: the same distance); the extension step likewise measures the
// nearest state to the sample again. A Dubins distance is six candidate curves' worth of sincos
// and atan2, the largest cost of a plan after the hull clearance. The memo is keyed by the two
// states' values, bit for bit, so a hit returns exactly what CompoundStateSpace::distance would
// compute for them, wherever the states live and however they were reused.

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

namespace auvsim {

class DubinsDepthSpace : public ompl::base::CompoundStateSpace {
 public:
  DubinsDepthSpace(const std::shared_ptr<ompl::base::DubinsStateSpace>& dubins,
                   const std::shared_ptr<ompl::base::RealVectorStateSpace>& depth)
      : memo_(kSlots) {
    addSubspace(dubins, 1.0);
    addSubspace(depth, 1.0);
    lock();
  }

  // Not thread-safe (the memo is shared scratch): a plan's search runs on one thread.
  double distance(const ompl::base::State* from, const ompl::base::State* to) const override {
    Entry key;
    key.from = ValuesOf(from);
    key.to = ValuesOf(to);
    Entry& slot = memo_[SlotOf(from, to)];
    if (slot.filled && std::memcmp(&slot.from, &key.from, sizeof(Values)) == 0 &&
        std::memcmp(&slot.to, &key.to, sizeof(Values)) == 0)
      return slot.distance;
    key.filled = true;
    key.distance = ompl::base::CompoundStateSpace::distance(from, to);
    slot = key;
    return key.distance;
  }

 private:
  // A neighbour query measures up to a few hundred pairs; the pointers hash them apart.
  static constexpr int kSlotBits = 11;
  static constexpr std::size_t kSlots = std::size_t{1} << kSlotBits;
  using Values = std::array<double, 4>;  // x, y, yaw, z
  struct Entry {
    bool filled = false;
    Values from{}, to{};
    double distance = 0.0;
  };

  static Values ValuesOf(const ompl::base::State* state) {
    const auto* compound = state->as<ompl::base::CompoundState>();
    const auto* se2 = compound->as<ompl::base::SE2StateSpace::StateType>(0);
    return {se2->getX(), se2->getY(), se2->getYaw(),
            compound->as<ompl::base::RealVectorStateSpace::StateType>(1)->values[0]};
  }

  static std::size_t SlotOf(const ompl::base::State* from, const ompl::base::State* to) {
    const auto a = reinterpret_cast<std::uintptr_t>(from) >> 4;
    const auto b = reinterpret_cast<std::uintptr_t>(to) >> 4;
    // The product's top bits mix all of both pointers' bits.
    return static_cast<std::size_t>(((a * 0x9E3779B97F4A7C15ull) ^ b) * 0xBF58476D1CE4E5B9ull >>
                                    (64 - kSlotBits));
  }

  mutable std::vector<Entry> memo_;
};

}  // namespace auvsim
