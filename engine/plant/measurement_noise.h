#pragma once
// Zero-mean Gaussian measurement noise on every observed state component, seeded per run so
// the same world and seed give the same observations.

#include <random>

#include "engine/common/types.h"

namespace auvsim {

class MeasurementNoise {
 public:
  MeasurementNoise(double variance, unsigned seed);
  VehicleState Apply(const VehicleState& truth);

 private:
  double sigma_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace auvsim
