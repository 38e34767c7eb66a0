// Route's arc-length queries, the ones the follower calls every control step: the windowed
// projection only looks at the segments overlapping [from, from + window], and FirstPoseFrom
// finds where that window starts.

#include "control/planning/route.h"

#include <gtest/gtest.h>

#include <vector>

namespace auvsim {
namespace {

// Poses 1 m apart: 10 m north, then 10 m east, then 10 m back south (a U: the last leg passes
// 10 m beside the first).
Route UTurnRoute() {
  std::vector<RoutePose> poses;
  for (int i = 0; i <= 10; ++i) poses.push_back({Vec3(i, 0, 0), 0.0});
  for (int i = 1; i <= 10; ++i) poses.push_back({Vec3(10, i, 0), 0.0});
  for (int i = 1; i <= 10; ++i) poses.push_back({Vec3(10 - i, 10, 0), 0.0});
  return Route(std::move(poses));
}

TEST(Route, FirstPoseFromFindsThePoseAtOrBeyondAnArcLength) {
  const Route route = UTurnRoute();
  ASSERT_DOUBLE_EQ(route.length(), 30.0);
  EXPECT_EQ(route.FirstPoseFrom(-1.0), 0u);
  EXPECT_EQ(route.FirstPoseFrom(0.0), 0u);
  EXPECT_EQ(route.FirstPoseFrom(12.0), 12u);  // exactly on a pose
  EXPECT_EQ(route.FirstPoseFrom(12.5), 13u);
  EXPECT_EQ(route.FirstPoseFrom(30.0), 30u);
  EXPECT_EQ(route.FirstPoseFrom(30.5), route.poses().size());
}

TEST(Route, ProjectionSeesOnlyTheSegmentsOfItsWindow) {
  const Route route = UTurnRoute();
  // Beside the start of the last leg (arc 21..30), 1 m from the first leg's point at x = 8.
  const Vec3 p(8, 1, 0);
  double d = 0.0;
  EXPECT_DOUBLE_EQ(route.Project(p, 0.0, 100.0, &d), 8.0);  // whole route: the first leg
  EXPECT_DOUBLE_EQ(d, 1.0);
  // A window starting inside a segment still sees that segment (arc 7.5 lies in 7..8).
  EXPECT_DOUBLE_EQ(route.Project(Vec3(7.6, 1, 0), 7.5, 1.0, &d), 7.6);
  EXPECT_DOUBLE_EQ(d, 1.0);
  // From arc 21 on only the last leg counts: its point x = 8 at arc 22, 9 m away.
  EXPECT_DOUBLE_EQ(route.Project(p, 21.0, 100.0, &d), 22.0);
  EXPECT_DOUBLE_EQ(d, 9.0);
  // A window past the end is clamped to the last segment.
  EXPECT_DOUBLE_EQ(route.Project(Vec3(-5, 10, 0), 40.0, 1.0, &d), 30.0);
  EXPECT_DOUBLE_EQ(d, 5.0);
}

}  // namespace
}  // namespace auvsim
