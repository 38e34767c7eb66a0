#include "engine/plant/measurement_noise.h"

#include <cmath>
#include <stdexcept>

namespace auvsim {
namespace {
// Decorrelates the measurement stream from the plant's current process, which uses `seed` as is.
constexpr unsigned long long kStreamSalt = 0x9E3779B97F4A7C15ull;
}  // namespace

MeasurementNoise::MeasurementNoise(double variance, unsigned seed)
    : sigma_(std::sqrt(variance)), rng_(static_cast<unsigned long long>(seed) ^ kStreamSalt) {
  if (!(variance >= 0.0) || !std::isfinite(variance)) {
    throw std::invalid_argument("MeasurementNoise: variance must be finite and non-negative");
  }
}

VehicleState MeasurementNoise::Apply(const VehicleState& truth) {
  if (sigma_ == 0.0) return truth;
  Vec12 x = ToVec12(truth);
  for (int i = 0; i < x.size(); ++i) x[i] += sigma_ * normal_(rng_);
  return FromVec12(x);
}

}  // namespace auvsim
