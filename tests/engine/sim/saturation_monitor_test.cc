#include "engine/sim/saturation_monitor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace auvsim {
namespace {

TEST(SaturationMonitor, LongRudderSaturationIsMeasuredAndReported) {
  ActuationSpec actuation;  // rudder limits +-0.2374 rad
  SaturationMonitor monitor(actuation);
  Eigen::VectorXd applied(3);
  for (int k = 0; k < 200; ++k) {  // 20 s at 0.1 s: rudder hard over for 12 s in the middle
    const double t = 0.1 * k;
    applied << 3.0, (t >= 4.0 && t < 16.0) ? actuation.rudder.max : 0.05, 0.0;
    monitor.Observe(t, 0.1, applied);
  }
  RunMetrics metrics;
  const auto warnings = monitor.Report(20.0, &metrics);
  const auto& group = metrics.controller_metrics.at("actuators");
  EXPECT_NEAR(group.at("rudder.longest_saturated_s"), 12.0, 1e-9);
  EXPECT_NEAR(group.at("rudder.saturated_fraction"), 0.6, 1e-9);
  EXPECT_EQ(group.at("thrust.saturated_fraction"), 0.0);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], ::testing::HasSubstr("rudder stayed at its limit for 12.0 s"));
}

TEST(SaturationMonitor, ZeroThrustIsRestNotSaturationAndShortBurstsAreNotWarned) {
  SaturationMonitor monitor(ActuationSpec{});
  Eigen::VectorXd applied = Eigen::VectorXd::Zero(3);
  for (int k = 0; k < 100; ++k) monitor.Observe(0.1 * k, 0.1, applied);
  applied[0] = 9.0;  // thrust max for 5 s
  for (int k = 100; k < 150; ++k) monitor.Observe(0.1 * k, 0.1, applied);
  RunMetrics metrics;
  EXPECT_TRUE(monitor.Report(15.0, &metrics).empty());
  EXPECT_NEAR(metrics.controller_metrics["actuators"]["thrust.longest_saturated_s"], 5.0, 1e-9);
}

}  // namespace
}  // namespace auvsim
