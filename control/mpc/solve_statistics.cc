#include "control/mpc/solve_statistics.h"

#include <algorithm>
#include <cmath>

namespace auvsim {
namespace {

double NearestRank(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * v.size()));
  return v[std::clamp<size_t>(rank, 1, v.size()) - 1];
}

}  // namespace

void SolveStatistics::Add(double wall_ms, int iterations, bool ok) {
  wall_ms_.push_back(wall_ms);
  iterations_.push_back(iterations);
  if (!ok) ++failures_;
}

double SolveStatistics::Percentile(double q) const { return NearestRank(wall_ms_, q); }

double SolveStatistics::Max() const {
  return wall_ms_.empty() ? 0.0 : *std::max_element(wall_ms_.begin(), wall_ms_.end());
}

double SolveStatistics::IterationsMedian() const { return NearestRank(iterations_, 0.5); }

}  // namespace auvsim
