// Wilson intervals and quantiles against values computed by hand (and by R: binom::binom.wilson,
// quantile(type = 7)).

#include "sweep/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace auvsim {
namespace {

TEST(Wilson95, MatchesTheClosedForm) {
  // 8 of 10: centre (0.8 + 1.9208/10) / 1.38415 = 0.71668, half-width 0.22641.
  const auto [lo, hi] = Wilson95(8, 10);
  EXPECT_NEAR(lo, 0.49016, 1e-4);
  EXPECT_NEAR(hi, 0.94332, 1e-4);
}

TEST(Wilson95, StaysInsideTheUnitIntervalAtTheEdges) {
  const auto [lo0, hi0] = Wilson95(0, 20);
  EXPECT_EQ(lo0, 0.0);
  EXPECT_NEAR(hi0, 0.16113, 1e-4);
  const auto [lo1, hi1] = Wilson95(20, 20);
  EXPECT_NEAR(lo1, 0.83887, 1e-4);
  EXPECT_EQ(hi1, 1.0);
}

TEST(Quantiles, InterpolateBetweenOrderStatistics) {
  const auto q = ComputeQuantiles({4, 1, 3, 2, NAN, 5});
  ASSERT_TRUE(q);
  EXPECT_EQ(q->n, 5);
  EXPECT_EQ(q->min, 1);
  EXPECT_EQ(q->max, 5);
  EXPECT_DOUBLE_EQ(q->median, 3);
  EXPECT_DOUBLE_EQ(q->p25, 2);
  EXPECT_DOUBLE_EQ(q->p05, 1.2);
  EXPECT_DOUBLE_EQ(q->p95, 4.8);
  EXPECT_DOUBLE_EQ(q->mean, 3);
  EXPECT_FALSE(ComputeQuantiles({NAN}));
}

}  // namespace
}  // namespace auvsim
