#include "engine/plant/measurement_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace auvsim {
namespace {

VehicleState SomeState() {
  VehicleState s;
  s.position = Vec3(1, 2, 3);
  s.euler = Vec3(0.1, -0.2, 0.3);
  s.nu << 1.5, 0.1, 0, 0.01, 0.02, 0.03;
  return s;
}

TEST(MeasurementNoise, ZeroVarianceIsExact) {
  MeasurementNoise noise(0.0, 3);
  EXPECT_EQ(ToVec12(noise.Apply(SomeState())), ToVec12(SomeState()));
}

// 20000 draws x 12 components: the sample std is within ~1.5 % (3 sigma) of sqrt(variance).
TEST(MeasurementNoise, AddsZeroMeanNoiseOfTheGivenVariance) {
  MeasurementNoise noise(1e-4, 3);
  const Vec12 truth = ToVec12(SomeState());
  const int n = 20000;
  Vec12 sum = Vec12::Zero(), sum_sq = Vec12::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec12 e = ToVec12(noise.Apply(SomeState())) - truth;
    sum += e;
    sum_sq += e.cwiseProduct(e);
  }
  for (int k = 0; k < 12; ++k) {
    EXPECT_NEAR(sum[k] / n, 0.0, 3 * 0.01 / std::sqrt(n)) << k;
    EXPECT_NEAR(std::sqrt(sum_sq[k] / n), 0.01, 0.015 * 0.01) << k;
  }
}

TEST(MeasurementNoise, SeedDeterminesTheStream) {
  MeasurementNoise a(1e-5, 9), b(1e-5, 9), c(1e-5, 10);
  const Vec12 xa = ToVec12(a.Apply(SomeState()));
  EXPECT_EQ(xa, ToVec12(b.Apply(SomeState())));
  EXPECT_NE(xa, ToVec12(c.Apply(SomeState())));
}

TEST(MeasurementNoise, RejectsNegativeVariance) {
  EXPECT_THROW(MeasurementNoise(-1.0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace auvsim
