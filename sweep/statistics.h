#pragma once
// The statistics of a sweep summary.

#include <optional>
#include <utility>
#include <vector>

namespace auvsim {

// Wilson score interval of a binomial proportion `successes / trials` at 95 % (z = 1.959964):
// unlike the normal approximation it stays inside [0, 1] and is honest at 0 or n successes.
// docs/references.md#wilson1927. trials > 0.
std::pair<double, double> Wilson95(long successes, long trials);

struct Quantiles {
  long n = 0;
  double min = 0, p05 = 0, p25 = 0, median = 0, p75 = 0, p95 = 0, max = 0, mean = 0;
};
// Of the finite values (NaNs dropped); nullopt when there are none. Quantiles interpolate
// linearly between order statistics (Hyndman & Fan type 7, R's and NumPy's default).
std::optional<Quantiles> ComputeQuantiles(std::vector<double> values);

}  // namespace auvsim
