#pragma once
// Exact nearest neighbours for the route planner's states (Dubins SE(2) x depth, route_planner.cc)
// at a fraction of the distance evaluations of a linear scan.
//
// Why: OMPL's default for RRT* is GNAT, which prunes by the triangle inequality; Dubins distances
// are not symmetric and break it, so GNAT returns approximate neighbours (a tree that wanders)
// while still evaluating hundreds of Dubins curves per query. Here every element carries its
// position, and |xy| + |dz| (a straight line is never longer than a Dubins curve between the
// same points) is a lower bound on the compound distance: the k elements with the smallest bound
// are measured first, the rest only when their bound could beat the k-th best. The result is the
// linear scan's, ties broken by insertion order, so it does not depend on the scan order.
//
// `T` is a planner's motion pointer with a `state` member (OMPL's RRT* and friends).

#include <ompl/base/State.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace auvsim {

template <class T>
class DubinsNearestNeighbors : public ompl::NearestNeighbors<T> {
 public:
  bool reportsSortedResults() const override { return true; }
  void clear() override { items_.clear(); }
  void add(const T& data) override { items_.push_back({data, PositionOf(data)}); }
  bool remove(const T& data) override {
    const auto it = std::find_if(items_.begin(), items_.end(),
                                 [&](const Item& item) { return item.data == data; });
    if (it == items_.end()) return false;
    items_.erase(it);
    return true;
  }
  T nearest(const T& data) const override {
    std::vector<T> one;
    nearestK(data, 1, one);
    if (one.empty()) throw ompl::Exception("No elements found in nearest neighbors data structure");
    return one.front();
  }
  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override {
    nbh.clear();
    k = std::min(k, items_.size());
    if (k == 0) return;
    FillBounds(data);
    std::nth_element(bounds_.begin(), bounds_.begin() + static_cast<std::ptrdiff_t>(k - 1),
                     bounds_.end());
    // best_: the k smallest (distance, index) so far, a max-heap on that order.
    best_.clear();
    for (std::size_t i = 0; i < k; ++i)
      best_.emplace_back(Distance(bounds_[i].second, data), bounds_[i].second);
    std::make_heap(best_.begin(), best_.end());
    for (std::size_t i = k; i < bounds_.size(); ++i) {
      if (bounds_[i].first > best_.front().first) continue;
      const std::pair<double, std::size_t> candidate(Distance(bounds_[i].second, data),
                                                     bounds_[i].second);
      if (candidate < best_.front()) {
        std::pop_heap(best_.begin(), best_.end());
        best_.back() = candidate;
        std::push_heap(best_.begin(), best_.end());
      }
    }
    Emit(&nbh);
  }
  void nearestR(const T& data, double radius, std::vector<T>& nbh) const override {
    nbh.clear();
    FillBounds(data);
    best_.clear();
    for (const auto& [bound, index] : bounds_) {
      if (bound > radius) continue;
      const double d = Distance(index, data);
      if (d <= radius) best_.emplace_back(d, index);
    }
    Emit(&nbh);
  }
  std::size_t size() const override { return items_.size(); }
  void list(std::vector<T>& data) const override {
    data.clear();
    for (const Item& item : items_) data.push_back(item.data);
  }

 private:
  struct Position {
    double x, y, z;
  };
  struct Item {
    T data;
    Position position;
  };
  // Below this relative amount a bound is trusted to stay below the distance despite rounding
  // in OMPL's Dubins length.
  static constexpr double kBoundSlack = 1e-9;

  static Position PositionOf(const T& data) {
    const auto* compound = data->state->template as<ompl::base::CompoundState>();
    const auto* se2 = compound->template as<ompl::base::SE2StateSpace::StateType>(0);
    return {se2->getX(), se2->getY(),
            compound->template as<ompl::base::RealVectorStateSpace::StateType>(1)->values[0]};
  }

  double Distance(std::size_t index, const T& data) const {
    return ompl::NearestNeighbors<T>::distFun_(items_[index].data, data);
  }

  void FillBounds(const T& data) const {
    const Position q = PositionOf(data);
    bounds_.clear();
    bounds_.reserve(items_.size());
    for (std::size_t i = 0; i < items_.size(); ++i) {
      const Position& p = items_[i].position;
      const double bound = std::hypot(p.x - q.x, p.y - q.y) + std::abs(p.z - q.z);
      bounds_.emplace_back(bound * (1.0 - kBoundSlack), i);
    }
  }

  void Emit(std::vector<T>* nbh) const {
    std::sort(best_.begin(), best_.end());
    for (const auto& [distance, index] : best_) nbh->push_back(items_[index].data);
  }

  std::vector<Item> items_;
  // Scratch of one query, kept to avoid allocating per query.
  mutable std::vector<std::pair<double, std::size_t>> bounds_, best_;
};

}  // namespace auvsim
