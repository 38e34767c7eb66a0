#include "render/attitude_indicator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace auvsim {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;
const Eigen::Vector2d kCentre(100.0, 50.0);
constexpr double kRadius = 30.0;

// lines: rim, horizon, the rungs within the rim, then the vehicle symbol.
const OverlayLine& Horizon(const AttitudeIndicator& a) { return a.lines.at(1); }

Eigen::Vector2d Mid(const OverlayLine& line) {
  return 0.5 * (line.points.front() + line.points.back());
}

TEST(AttitudeIndicator, LevelHorizonIsTheHorizontalDiameter) {
  const AttitudeIndicator a = MakeAttitudeIndicator(Vec3::Zero(), kCentre, kRadius);
  ASSERT_EQ(a.lines.size(), 7u);  // rim, horizon, 4 rungs (+-10, +-20 degrees), vehicle symbol
  const OverlayLine& horizon = Horizon(a);
  EXPECT_NEAR((Mid(horizon) - kCentre).norm(), 0.0, 1e-12);
  EXPECT_NEAR(horizon.points[0].y(), horizon.points[1].y(), 1e-12);
  EXPECT_NEAR((horizon.points[1] - horizon.points[0]).norm(), 2 * kRadius, 1e-9);
  for (const Eigen::Vector2d& p : a.lines.front().points) {
    EXPECT_NEAR((p - kCentre).norm(), kRadius, 1e-9);
  }
}

// Nose up: the horizon drops (y grows) by radius / 30 degrees per radian and the +10 degree
// rung comes to the centre.
TEST(AttitudeIndicator, PitchUpMovesTheHorizonDown) {
  const AttitudeIndicator a = MakeAttitudeIndicator(Vec3(0, 10 * kDeg, 0), kCentre, kRadius);
  EXPECT_NEAR(Mid(Horizon(a)).y() - kCentre.y(), kRadius / 3.0, 1e-9);
  bool rung_at_centre = false;
  for (size_t k = 2; k + 1 < a.lines.size(); ++k) {
    rung_at_centre |= (Mid(a.lines[k]) - kCentre).norm() < 1e-9;
  }
  EXPECT_TRUE(rung_at_centre);
  EXPECT_THAT(a.labels.at(1).text, HasSubstr("+10.0"));
}

// Starboard down: the seen horizon turns anticlockwise, its right end rising by the roll angle.
TEST(AttitudeIndicator, RollToStarboardRaisesTheHorizonsRightEnd) {
  const AttitudeIndicator a = MakeAttitudeIndicator(Vec3(20 * kDeg, 0, 0), kCentre, kRadius);
  const Eigen::Vector2d d = Horizon(a).points[1] - Horizon(a).points[0];
  EXPECT_GT(d.x(), 0);
  EXPECT_NEAR(std::atan2(-d.y(), d.x()), 20 * kDeg, 1e-12);
  EXPECT_THAT(a.labels.at(2).text, HasSubstr("+20.0"));
}

// Beyond full scale the horizon stays just inside the rim instead of vanishing.
TEST(AttitudeIndicator, SteepPitchPinsTheHorizonInsideTheRim) {
  const AttitudeIndicator a = MakeAttitudeIndicator(Vec3(0, -70 * kDeg, 0), kCentre, kRadius);
  const OverlayLine& horizon = Horizon(a);
  EXPECT_NEAR(Mid(horizon).y() - kCentre.y(), -0.95 * kRadius, 1e-9);
  for (const Eigen::Vector2d& p : horizon.points) {
    EXPECT_NEAR((p - kCentre).norm(), kRadius, 1e-9);
  }
}

TEST(AttitudeIndicator, HeadingLabelIsZeroTo360Degrees) {
  const AttitudeIndicator a =
      MakeAttitudeIndicator(Vec3(0, 0, -0.5 * std::numbers::pi), kCentre, kRadius);
  EXPECT_EQ(a.labels.at(0).text, "heading 270.0");
  EXPECT_GT(a.labels.at(0).x, kCentre.x() + kRadius);  // right of the rim
}

}  // namespace
}  // namespace auvsim
