#pragma once
// AvoidanceEnv's observation, reward and end flags for one simulation (python/auvsim/envs.py
// documents them), computed in C++ so that VectorEnv's threads compute them beside the steps
// instead of Python after them, one batch at a time with the GIL held.

#include <array>
#include <vector>

#include "python/src/bindings.h"

namespace auvsim::python {

struct AvoidanceTerms {
  static constexpr int kNearest = 3;    // obstacles described, nearest first
  static constexpr double kFar = 50.0;  // m: ranges and clearance are clipped here
  static constexpr double kSafe = 1.0;  // m: closer than this costs reward
  static constexpr int kSize = 14 + 4 * kNearest;

  std::array<float, kSize> observation{};
  double reward = 0.0;
  double distance = 0.0;  // of the true CB to the goal, the next step's `previous_distance`
  bool terminated = false, truncated = false;
};

// The episode's constants: the goal, each obstacle's size (its largest horizontal semi-axis, 0
// for a mesh; obstacles without a size count as points) and the episode's duration.
struct AvoidanceEpisode {
  const double* goal;   // 3
  const double* sizes;  // `size_count`
  int size_count;
  double duration;
};

AvoidanceTerms EvaluateAvoidance(const Simulation& s, const AvoidanceEpisode& episode,
                                 double previous_distance);

// The terms of a batch of n simulations: `episode` is AvoidanceEnv's stacked episode constants
// (a dict with "goal" (n, 3), "sizes" (n, m) and "duration" (n,)) and `previous` the distances
// of the step before (n,). Checked and read with the GIL held; Evaluate(i, s) may then run on
// any thread without it (each i writes only its own row); Into adds "observation" (n, D)
// float32, "reward", "distance", "terminated" and "truncated" to a batch dict.
class AvoidanceBatch {
 public:
  AvoidanceBatch(const py::dict& episode, const py::handle& previous, py::ssize_t n);
  void Evaluate(py::ssize_t i, const Simulation& s);
  void Into(py::dict* batch) const;

 private:
  using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
  Doubles goal_, sizes_, duration_, previous_;
  py::array_t<float> observation_;
  py::array_t<double> reward_, distance_;
  py::array_t<bool> terminated_, truncated_;
  // Taken with the GIL held: Evaluate touches no Python object.
  const double *goal_at_, *sizes_at_, *duration_at_, *previous_at_;
  int size_columns_;
  float* observation_at_;
  double *reward_at_, *distance_at_;
  bool *terminated_at_, *truncated_at_;
};

}  // namespace auvsim::python
