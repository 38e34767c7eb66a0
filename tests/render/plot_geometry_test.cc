#include "render/plot_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace auvsim {
namespace {

// A unit cube centred on its frame's origin, 12 outward triangles.
TriangleMesh UnitCube() {
  TriangleMesh cube;
  for (int i = 0; i < 8; ++i) {
    cube.vertices.emplace_back((i & 1) - 0.5, ((i >> 1) & 1) - 0.5, ((i >> 2) & 1) - 0.5);
  }
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return cube;
}

double Length(const std::vector<Polyline2>& lines) {
  double total = 0.0;
  for (const Polyline2& line : lines) {
    for (size_t i = 1; i < line.size(); ++i) total += (line[i] - line[i - 1]).norm();
  }
  return total;
}

TEST(PlotGeometry, EllipsoidCutShrinksWithDepthOffsetAndVanishesBeyondIt) {
  EllipsoidSpec rock;
  rock.position = Vec3(10, 5, 20);
  rock.radii = Vec3(4, 2, 5);
  const ObstacleSpec spec = rock;
  const PlacedObstacle placed{&spec, nullptr, rock.position};

  const auto middle = CrossSection(placed, 20.0);
  ASSERT_EQ(middle.size(), 1u);
  EXPECT_NEAR(middle[0].front().x(), 14.0, 1e-12);  // a = 4 at the centre's depth
  const auto off = CrossSection(placed, 23.0);      // dz / rz = 0.6: scale 0.8
  ASSERT_EQ(off.size(), 1u);
  EXPECT_NEAR(off[0].front().x(), 10.0 + 0.8 * 4.0, 1e-12);
  EXPECT_TRUE(CrossSection(placed, 25.5).empty());

  const auto extent = VerticalExtent(placed, Vec2(10, 5));
  ASSERT_TRUE(extent);
  EXPECT_NEAR(extent->first, 15.0, 1e-12);
  EXPECT_NEAR(extent->second, 25.0, 1e-12);
  const auto half_way = VerticalExtent(placed, Vec2(10 + 4 * 0.6, 5));  // 5 * sqrt(1 - 0.36)
  ASSERT_TRUE(half_way);
  EXPECT_NEAR(half_way->second - half_way->first, 2 * 5 * 0.8, 1e-12);
  EXPECT_FALSE(VerticalExtent(placed, Vec2(14.1, 5)));
  EXPECT_EQ(DepthRange(placed), std::pair(15.0, 25.0));
}

TEST(PlotGeometry, CylinderSpansItsHeightInsideItsEllipse) {
  CylinderSpec pillar;
  pillar.position = Vec3(0, 0, 10);
  pillar.radii = Eigen::Vector2d(1, 3);
  pillar.height = 6;
  const ObstacleSpec spec = pillar;
  const PlacedObstacle placed{&spec, nullptr, pillar.position};
  EXPECT_EQ(VerticalExtent(placed, Vec2(0, 2.9)), std::pair(7.0, 13.0));
  EXPECT_FALSE(VerticalExtent(placed, Vec2(1.01, 0)));
  EXPECT_EQ(CrossSection(placed, 12.9).size(), 1u);
  EXPECT_TRUE(CrossSection(placed, 13.1).empty());
}

TEST(PlotGeometry, RotatedMeshFootprintCutAndExtentComeFromItsTriangles) {
  const TriangleMesh cube = UnitCube();
  MeshSpec block;
  block.position = Vec3(3, 4, 8);
  block.orientation = Vec3(0, 0, std::numbers::pi / 4);  // yaw 45 degrees: a diamond from above
  const ObstacleSpec spec = block;
  const PlacedObstacle placed{&spec, &cube, block.position};

  const Polyline2 outline = FootprintOutline(placed);
  ASSERT_EQ(outline.size(), 5u);  // four corners, closed
  EXPECT_EQ(outline.front(), outline.back());
  for (size_t i = 0; i + 1 < outline.size(); ++i) {
    EXPECT_NEAR((outline[i] - Vec2(3, 4)).norm(), std::sqrt(0.5), 1e-12);
  }
  // The cut at mid-height runs around the four side faces: perimeter 4.
  const auto cut = CrossSection(placed, 8.1);
  EXPECT_EQ(cut.size(), 8u);
  EXPECT_NEAR(Length(cut), 4.0, 1e-9);
  EXPECT_TRUE(CrossSection(placed, 8.6).empty());

  const auto extent = VerticalExtent(placed, Vec2(3.6, 4.0));  // inside the diamond
  ASSERT_TRUE(extent);
  EXPECT_NEAR(extent->first, 7.5, 1e-12);
  EXPECT_NEAR(extent->second, 8.5, 1e-12);
  EXPECT_FALSE(VerticalExtent(placed, Vec2(3.45, 4.45)));  // inside the unrotated square only
  EXPECT_NEAR(DepthRange(placed).first, 7.5, 1e-12);

  // 12 cube edges + 6 face diagonals; the diagonals lie in flat faces, so not creases.
  EXPECT_EQ(Wireframe(placed).size(), 18u);
  EXPECT_EQ(Wireframe(placed, 0).size(), 12u);
}

TEST(PlotGeometry, ConvexHullDropsInteriorAndCollinearPoints) {
  const Polyline2 hull =
      ConvexHull({Vec2(0, 0), Vec2(2, 0), Vec2(1, 0), Vec2(2, 2), Vec2(0, 2), Vec2(1, 1)});
  ASSERT_EQ(hull.size(), 5u);
  double area = 0.0;  // shoelace: counter-clockwise gives a positive area
  for (size_t i = 0; i + 1 < hull.size(); ++i) {
    area += hull[i].x() * hull[i + 1].y() - hull[i + 1].x() * hull[i].y();
  }
  EXPECT_NEAR(0.5 * area, 4.0, 1e-12);
}

TEST(PlotGeometry, PlaceObstacleTakesTheRecordedPositionOfAMovingObstacle) {
  World world;
  EllipsoidSpec rock;
  rock.position = Vec3(1, 2, 3);
  world.spec.obstacles = {rock, rock};
  RunRecord record;
  record.obstacle_tracks[1] = ObstacleTrack{{0.0, 10.0}, {Vec3(0, 0, 0), Vec3(10, 0, 0)}};
  EXPECT_EQ(PlaceObstacle(world, record, 0, 5.0).position, Vec3(1, 2, 3));
  EXPECT_TRUE(PlaceObstacle(world, record, 1, 5.0).position.isApprox(Vec3(5, 0, 0)));
  EXPECT_THROW(PlaceObstacle(world, record, 2, 0.0), std::out_of_range);
}

}  // namespace
}  // namespace auvsim
