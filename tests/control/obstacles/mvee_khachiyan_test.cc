// MVEE: enclosure of every input point (tolerance 1e-9 on the level (p-c)^T A (p-c) <= 1,
// i.e. rounding only) and near-minimality against ellipsoids whose MVEE is known.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "control/obstacles/mvee.h"

namespace auvsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Vec3> EllipsoidSurface(const Vec3& c, const Mat3& r, const Vec3& a, int n) {
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i)
    for (int j = 1; j < n; ++j) {
      const double th = 2 * kPi * i / n, ph = kPi * j / n;
      pts.push_back(c + r * a.cwiseProduct(Vec3(std::sin(ph) * std::cos(th),
                                                std::sin(ph) * std::sin(th), std::cos(ph))));
    }
  pts.push_back(c + r * Vec3(0, 0, a.z()));
  pts.push_back(c - r * Vec3(0, 0, a.z()));
  return pts;
}

TEST(MveeTest, RandomCloudsAreEnclosed) {
  std::mt19937 rng(4);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    std::vector<Vec3> pts;
    const Vec3 stretch(1 + 3 * std::abs(g(rng)), 1 + std::abs(g(rng)), 0.2 + std::abs(g(rng)));
    for (int i = 0; i < 50 + 40 * k; ++i)
      pts.push_back(Vec3(g(rng), g(rng), g(rng)).cwiseProduct(stretch) + Vec3(5, -2, 1));
    const EllipsoidPiece e = MinimumVolumeEnclosingEllipsoid(pts);
    for (const Vec3& p : pts) EXPECT_LE(e.Level(p), 1.0 + 1e-9);
    EXPECT_NEAR(e.rotation.determinant(), 1.0, 1e-9);
  }
}

TEST(MveeTest, RecoversAKnownRotatedEllipsoid) {
  const Vec3 c(1.0, -2.0, 3.0), a(4.0, 1.5, 0.7);
  const Mat3 r = (Eigen::AngleAxisd(0.7, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.4, Vec3::UnitY()))
                     .toRotationMatrix();
  std::vector<Vec3> pts = EllipsoidSurface(c, r, a, 40);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < 300; ++i) pts.push_back(c + r * a.cwiseProduct(Vec3(u(rng), u(rng), u(rng))));
  const EllipsoidPiece e = MinimumVolumeEnclosingEllipsoid(pts);
  for (const Vec3& p : pts) EXPECT_LE(e.Level(p), 1.0 + 1e-9);
  // The sampled surface's MVEE is the ellipsoid itself; tolerance 1e-4 on the optimality gap gives
  // volume within ~1.5e-4 relative and the sampling a bit more: 1 % on volume and radii.
  const double true_volume = 4.0 / 3.0 * kPi * a.prod();
  EXPECT_LE(e.Volume(), 1.01 * true_volume);
  EXPECT_GE(e.Volume(), 0.97 * true_volume);  // inscribed polytope is slightly smaller
  EXPECT_NEAR((e.center - c).norm(), 0.0, 0.02);
  Vec3 sorted = e.radii;
  std::sort(sorted.data(), sorted.data() + 3);
  EXPECT_NEAR(sorted[2], 4.0, 0.04);
  EXPECT_NEAR(sorted[1], 1.5, 0.015);
  EXPECT_NEAR(sorted[0], 0.7, 0.007);
}

TEST(MveeTest, CubeGivesTheCircumscribedSphere) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  const EllipsoidPiece e = MinimumVolumeEnclosingEllipsoid(pts);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.radii[k], std::sqrt(3.0), 1e-3);
  EXPECT_NEAR(e.center.norm(), 0.0, 1e-3);  // weights converge ~ sqrt(gap tolerance 1e-4)
}

TEST(MveeTest, FlatSetIsPaddedToMinimumThickness) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) pts.emplace_back(i, j, 0.0);
  MveeOptions options;
  options.min_thickness = 0.02;
  const EllipsoidPiece e = MinimumVolumeEnclosingEllipsoid(pts, options);
  for (const Vec3& p : pts) {
    EXPECT_LE(e.Level(p), 1.0 + 1e-9);
    EXPECT_LE(e.Level(p + Vec3(0, 0, 0.01)), 1.0 + 1e-9);
  }
  EXPECT_GT(e.radii.minCoeff(), 0.0);
}

TEST(MveeTest, BadInputIsRejected) {
  EXPECT_THROW(MinimumVolumeEnclosingEllipsoid({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}),
               std::invalid_argument);
  std::vector<Vec3> line;
  for (int i = 0; i < 10; ++i) line.emplace_back(i, 0, 0);
  EXPECT_THROW(MinimumVolumeEnclosingEllipsoid(line), std::invalid_argument);
  std::vector<Vec3> nan(5, Vec3::Zero());
  nan[2].x() = std::nan("");
  EXPECT_THROW(MinimumVolumeEnclosingEllipsoid(nan), std::invalid_argument);
}

TEST(MveeTest, ConvexHullVolumeOfCube) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1 ? 2 : 0, i & 2 ? 3 : 0, i & 4 ? 4 : 0);
  pts.emplace_back(1, 1, 1);  // interior
  const ConvexHull hull = ComputeConvexHull(pts);
  EXPECT_NEAR(hull.volume, 24.0, 1e-9);
  EXPECT_EQ(hull.vertices.size(), 8u);
}

}  // namespace
}  // namespace auvsim
