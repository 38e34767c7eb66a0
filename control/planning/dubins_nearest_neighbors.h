#pragma once
// Exact nearest neighbours for the route planner's states (Dubins SE(2) x depth, route_planner.cc)
// at a fraction of the distance evaluations of a linear scan.
//
// Why: OMPL's default for RRT* is GNAT, which prunes by the triangle inequality; Dubins distances
// are not symmetric and break it, so GNAT returns approximate neighbours (a tree that wanders)
// while still evaluating hundreds of Dubins curves per query. Here every element carries its
// pose, and DubinsDistanceLowerBound (below) is a lower bound on the compound distance: the k
// elements with the smallest bound are measured first, the rest only when their bound could beat
// the k-th best. The result is the linear scan's, ties broken by insertion order, so it does not
// depend on the scan order.
//
// `T` is a planner's motion pointer with a `state` member (OMPL's RRT* and friends).

#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "control/planning/dubins_depth_space.h"

namespace auvsim {

namespace dubins_bound {
// Slack (in radii, and radians) that covers OMPL's Dubins tolerances: its mod2pi snaps turns
// within 5e-7 of 0 or 2 pi (the curve it measures then ends up to 5e-7 rad and 5e-7 of its
// straight part off the state), circles closer than two radii by 2.5e-8 radii count as touching,
// and states closer than 1e-6 radii with headings within 1e-6 get the straight-line length.
// 1e-5 radius (37 um at 3.7 m) and 1e-6 of the distance cost the pruning nothing.
constexpr double kSlack = 1e-5;
constexpr double kRelativeSlack = 1e-6;
// Below this many radii apart the direction between two positions is not used.
constexpr double kDirectionFloor = 1e-3;
constexpr double kTwoPi = 2.0 * M_PI;

// |angle| wrapped to [0, pi].
inline double WrappedAbs(double angle) {
  angle = std::abs(angle);
  if (angle > kTwoPi) angle = std::fmod(angle, kTwoPi);
  return angle > M_PI ? kTwoPi - angle : angle;
}

// Width of the shortest arc of the circle that holds the three angles.
inline double ArcWidth(double a, double b, double c) {
  double v[3] = {std::fmod(a, kTwoPi), std::fmod(b, kTwoPi), std::fmod(c, kTwoPi)};
  for (double& x : v)
    if (x < 0.0) x += kTwoPi;
  std::sort(v, v + 3);
  const double largest_gap = std::max({v[1] - v[0], v[2] - v[1], kTwoPi - (v[2] - v[0])});
  return kTwoPi - largest_gap;
}
}  // namespace dubins_bound

// A lower bound on OMPL's distance from (x0, y0, z0, yaw0) to (x1, y1, z1, yaw1) in the Dubins
// (turning radius `radius`) x depth space: Dubins length + |dz|. A curve of length L with
// curvature <= 1 / radius turns its heading at most L / radius in total, so
//   L >= radius * |yaw1 - yaw0| (wrapped to [0, pi]),
// and, sharper, the headings it takes form one interval I of width <= L / radius holding yaw0
// and yaw1; when that width is below pi, the displacement (an integral of unit vectors at
// headings in I) points into I too, so I holds the direction phi from start to end and
//   L >= radius * min(pi, shortest arc holding yaw0, yaw1 and phi).
// With `use_direction` false the direction is left out (no atan2, for a cheap first pass).
// A straight line is never longer: L >= |xy|. Every term gives up some slack (dubins_bound).
inline double DubinsDistanceLowerBound(double dx, double dy, double dz, double yaw0, double yaw1,
                                       double radius, bool use_direction) {
  using namespace dubins_bound;
  const double planar = std::sqrt(dx * dx + dy * dy);
  double turn = WrappedAbs(yaw1 - yaw0) - kSlack;
  if (use_direction && planar >= kDirectionFloor * radius) {
    // A position off by kSlack radii turns the direction by up to about kSlack * radius / planar.
    const double arc = ArcWidth(yaw0, yaw1, std::atan2(dy, dx));
    turn = std::max(turn, std::min(M_PI, arc) - kSlack - kSlack * radius / planar);
  }
  const double dubins = std::max(planar * (1.0 - kRelativeSlack) - kSlack * radius, radius * turn);
  return (std::max(dubins, 0.0) + std::abs(dz)) * (1.0 - 1e-9);
}

template <class T>
class DubinsNearestNeighbors : public ompl::NearestNeighbors<T> {
 public:
  // `radius`: the Dubins turning radius of the space whose distance the structure is given.
  explicit DubinsNearestNeighbors(double radius) : radius_(radius) {}

  bool reportsSortedResults() const override { return true; }
  void clear() override { items_.clear(); }
  void add(const T& data) override { items_.push_back({data, PoseOf(data)}); }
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
    const Pose query = FillBounds(data);
    std::nth_element(bounds_.begin(), bounds_.begin() + static_cast<std::ptrdiff_t>(k - 1),
                     bounds_.end());
    // best_: the k smallest (distance, index) so far, a max-heap on that order.
    best_.clear();
    for (std::size_t i = 0; i < k; ++i)
      best_.emplace_back(Distance(bounds_[i].second, data), bounds_[i].second);
    std::make_heap(best_.begin(), best_.end());
    for (std::size_t i = k; i < bounds_.size(); ++i) {
      if (bounds_[i].first > best_.front().first) continue;
      if (SharpBound(bounds_[i].second, query) > best_.front().first) continue;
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
    const Pose query = FillBounds(data);
    best_.clear();
    for (const auto& [bound, index] : bounds_) {
      if (bound > radius || SharpBound(index, query) > radius) continue;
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
  using Pose = DubinsDepthPose;
  struct Item {
    T data;
    Pose pose;
  };

  static Pose PoseOf(const T& data) { return DecodeDubinsDepth(data->state); }

  double Distance(std::size_t index, const T& data) const {
    return ompl::NearestNeighbors<T>::distFun_(items_[index].data, data);
  }

  // The bound from element `index` to `query` (the distance's direction), with or without the
  // direction between them.
  double Bound(std::size_t index, const Pose& query, bool use_direction) const {
    const Pose& p = items_[index].pose;
    return DubinsDistanceLowerBound(query.x - p.x, query.y - p.y, query.z - p.z, p.yaw, query.yaw,
                                    radius_, use_direction);
  }
  // Asked only of elements the cheap bound did not rule out: it costs an atan2.
  double SharpBound(std::size_t index, const Pose& query) const {
    return Bound(index, query, true);
  }

  // The cheap bounds of every element to the query; returns the query's pose.
  Pose FillBounds(const T& data) const {
    const Pose q = PoseOf(data);
    bounds_.clear();
    bounds_.reserve(items_.size());
    for (std::size_t i = 0; i < items_.size(); ++i) bounds_.emplace_back(Bound(i, q, false), i);
    return q;
  }

  void Emit(std::vector<T>* nbh) const {
    std::sort(best_.begin(), best_.end());
    for (const auto& [distance, index] : best_) nbh->push_back(items_[index].data);
  }

  double radius_;
  std::vector<Item> items_;
  // Scratch of one query, kept to avoid allocating per query.
  mutable std::vector<std::pair<double, std::size_t>> bounds_, best_;
};

}  // namespace auvsim
