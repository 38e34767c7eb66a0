// Obstacle selection rules (paper §3.2) of control/obstacles/selection.h.

#include <gtest/gtest.h>

#include "control/obstacles/selection.h"

namespace auvsim {
namespace {

ObstacleSelectionSpec Spec(const std::string& mode) {
  ObstacleSelectionSpec s;
  s.mode = mode;
  s.angle = M_PI / 2;
  s.dir = 3.0;
  s.range = 30.0;
  s.max_obstacles = 2;
  return s;
}

TEST(MpcSelectionTest, NearestPicksTheNearestAheadAndIgnoresObstaclesBehind) {
  ObstacleSelector sel(Spec("nearest"));
  // Heading east (+y). Obstacle 0 is behind (4 m), obstacle 1 ahead at 10 m, 2 ahead at 6 m.
  std::vector<SelectionCandidate> c = {
      {0, Vec3(0, -4, 0), true}, {1, Vec3(0, 10, 0), true}, {2, Vec3(2, 6, 0), true}};
  EXPECT_EQ(sel.Select(Vec3::Zero(), M_PI / 2, c), std::vector<int>{2});
}

TEST(MpcSelectionTest, NearestKeepsAnObstacleCloserThanDirEvenBehind) {
  ObstacleSelector sel(Spec("nearest"));
  std::vector<SelectionCandidate> c = {{0, Vec3(0, 2.5, 0), true}, {1, Vec3(0, 8, 0), true}};
  EXPECT_EQ(sel.Select(Vec3::Zero(), M_PI / 2, c), std::vector<int>{0});
  // The vehicle has passed obstacle 0 (now behind, still within dir): it stays observed.
  EXPECT_EQ(sel.Select(Vec3(0, 4.5, 0), M_PI / 2, c), std::vector<int>{0});
  // Beyond dir and behind: the next one ahead is taken.
  EXPECT_EQ(sel.Select(Vec3(0, 6, 0), M_PI / 2, c), std::vector<int>{1});
}

TEST(MpcSelectionTest, NearestPrefersTheObservedObstacleAmongThoseWithinDir) {
  ObstacleSelector sel(Spec("nearest"));
  std::vector<SelectionCandidate> c = {{0, Vec3(0, 2.0, 0), true}, {1, Vec3(0, 4.0, 0), true}};
  EXPECT_EQ(sel.Select(Vec3::Zero(), M_PI / 2, c), std::vector<int>{0});
  // Now 1 is nearer, but 0 is still within dir: keep it.
  EXPECT_EQ(sel.Select(Vec3(0, 3.2, 0), M_PI / 2, c), std::vector<int>{0});
}

TEST(MpcSelectionTest, PlanarDistanceIgnoresDepthForCylinders) {
  ObstacleSelector sel(Spec("nearest"));
  std::vector<SelectionCandidate> c = {{0, Vec3(0, 2, 50), true}, {1, Vec3(0, 2.5, 0), false}};
  EXPECT_EQ(sel.Select(Vec3::Zero(), M_PI / 2, c), std::vector<int>{0});
}

TEST(MpcSelectionTest, AllTakesEveryObstacleInRangeNearestFirstUpToTheLimit) {
  ObstacleSelector sel(Spec("all"));
  std::vector<SelectionCandidate> c = {{0, Vec3(0, -5, 0), false},
                                       {1, Vec3(0, 40, 0), false},
                                       {2, Vec3(3, 0, 0), false},
                                       {3, Vec3(0, 9, 0), false}};
  EXPECT_EQ(sel.Select(Vec3::Zero(), 0.0, c), (std::vector<int>{2, 0}));
  EXPECT_EQ(sel.MaxSelected(), 2);
}

}  // namespace
}  // namespace auvsim
