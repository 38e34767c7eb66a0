#include "python/src/avoidance_terms.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/geometry/pose.h"

namespace auvsim::python {

AvoidanceTerms EvaluateAvoidance(const Simulation& s, const AvoidanceEpisode& episode,
                                 double previous_distance) {
  using T = AvoidanceTerms;
  T out;
  const VehicleState& m = s.measured_state();
  const Vec3 goal(episode.goal[0], episode.goal[1], episode.goal[2]);
  float* o = out.observation.data();
  for (int i = 0; i < 6; ++i) o[i] = static_cast<float>(m.nu[i]);
  for (int i = 0; i < 3; ++i) o[6 + i] = static_cast<float>(m.euler[i]);
  // NED vectors into the body frame: R^T v, R from the measured attitude, once per evaluation.
  const Mat3 to_body = RotationFromEuler(m.euler).transpose();
  const Vec3 to_goal = goal - m.position;
  const Vec3 goal_body = to_body * to_goal;
  for (int i = 0; i < 3; ++i) o[9 + i] = static_cast<float>(goal_body[i]);
  o[12] = static_cast<float>(to_goal.norm());
  o[13] = static_cast<float>(std::min(std::max(s.clearance(), -1.0), T::kFar));

  // The nearest obstacles by centre range less size; absent ones are [0, 0, 0, far].
  const ObstacleStates& obstacles = s.obstacles();
  const int count = static_cast<int>(obstacles.size());
  std::vector<double> range(count);
  for (int j = 0; j < count; ++j) {
    const double size = j < episode.size_count ? episode.sizes[j] : 0.0;
    range[j] = (obstacles[j].position - m.position).norm() - size;
  }
  const int k = std::min(T::kNearest, count);
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::partial_sort(order.begin(), order.begin() + k, order.end(), [&](int a, int b) {
    return range[a] < range[b] || (range[a] == range[b] && a < b);
  });
  for (int q = 0; q < T::kNearest; ++q) {
    float* row = o + 14 + 4 * q;
    row[0] = row[1] = row[2] = 0.0f;
    row[3] = static_cast<float>(T::kFar);
    if (q >= k) continue;
    const Vec3 body = to_body * (obstacles[order[q]].position - m.position);
    for (int i = 0; i < 3; ++i) row[i] = static_cast<float>(body[i]);
    row[3] = static_cast<float>(std::min(range[order[q]], T::kFar));
  }

  out.distance = (goal - s.state().position).norm();
  const bool fault = s.done() && !s.goal_reached() && s.time() < episode.duration - 1e-9;
  out.terminated = s.collided() || s.goal_reached() || fault;
  out.truncated = s.done() && !out.terminated;
  out.reward = previous_distance - out.distance;
  out.reward -= 0.5 * std::min(std::max(T::kSafe - s.clearance(), 0.0), T::kSafe);
  if (s.collided()) out.reward -= 50.0;
  if (s.goal_reached()) out.reward += 50.0;
  return out;
}

namespace {

py::array_t<double, py::array::c_style | py::array::forcecast> Checked(const py::handle& values,
                                                                       const char* what,
                                                                       py::ssize_t rows, int ndim,
                                                                       py::ssize_t columns) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!a || a.ndim() != ndim || a.shape(0) != rows || (columns >= 0 && a.shape(1) != columns)) {
    throw py::value_error(std::string("avoidance terms: ") + what + ": expected " +
                          std::to_string(ndim) + "-d float64 with " + std::to_string(rows) +
                          " rows" + (columns >= 0 ? " of " + std::to_string(columns) : ""));
  }
  return a;
}

}  // namespace

AvoidanceBatch::AvoidanceBatch(const py::dict& episode, const py::handle& previous, py::ssize_t n)
    : goal_(Checked(episode["goal"], "goal", n, 2, 3)),
      sizes_(Checked(episode["sizes"], "sizes", n, 2, -1)),
      duration_(Checked(episode["duration"], "duration", n, 1, -1)),
      previous_(Checked(previous, "previous distance", n, 1, -1)),
      observation_({n, py::ssize_t{AvoidanceTerms::kSize}}),
      reward_(n),
      distance_(n),
      terminated_(n),
      truncated_(n),
      goal_at_(goal_.data()),
      sizes_at_(sizes_.data()),
      duration_at_(duration_.data()),
      previous_at_(previous_.data()),
      size_columns_(static_cast<int>(sizes_.shape(1))),
      observation_at_(observation_.mutable_data()),
      reward_at_(reward_.mutable_data()),
      distance_at_(distance_.mutable_data()),
      terminated_at_(terminated_.mutable_data()),
      truncated_at_(truncated_.mutable_data()) {}

void AvoidanceBatch::Evaluate(py::ssize_t i, const Simulation& s) {
  const AvoidanceEpisode episode{goal_at_ + 3 * i, sizes_at_ + size_columns_ * i, size_columns_,
                                 duration_at_[i]};
  const AvoidanceTerms t = EvaluateAvoidance(s, episode, previous_at_[i]);
  std::copy(t.observation.begin(), t.observation.end(),
            observation_at_ + AvoidanceTerms::kSize * i);
  reward_at_[i] = t.reward;
  distance_at_[i] = t.distance;
  terminated_at_[i] = t.terminated;
  truncated_at_[i] = t.truncated;
}

void AvoidanceBatch::Into(py::dict* batch) const {
  (*batch)["observation"] = observation_;
  (*batch)["reward"] = reward_;
  (*batch)["distance"] = distance_;
  (*batch)["terminated"] = terminated_;
  (*batch)["truncated"] = truncated_;
}

}  // namespace auvsim::python
