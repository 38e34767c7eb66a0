#pragma once
// Per-run figures of the MPC solver: counts, wall-time percentiles, iterations.

#include <vector>

namespace auvsim {

class SolveStatistics {
 public:
  void Add(double wall_ms, int iterations, bool ok);
  void AddFailure() { ++failures_; }
  int solves() const { return static_cast<int>(wall_ms_.size()); }
  int failures() const { return failures_; }
  // Nearest-rank percentile of the solve wall times (0 with no solves), q in [0, 1].
  double Percentile(double q) const;
  double Max() const;
  double IterationsMedian() const;

 private:
  std::vector<double> wall_ms_;
  std::vector<double> iterations_;
  int failures_ = 0;
};

}  // namespace auvsim
