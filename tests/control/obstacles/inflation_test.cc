// Soundness of the obstacle inflation (control/obstacles/inflation.h).

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/obstacles/inflation.h"

namespace auvsim {
namespace {

// The inflated ellipsoid must contain E + B_r: its support function dominates
// h_E(n) + r |n| in every direction (equivalent to containment for convex sets).
// Checked on 20000 random directions; slack 1e-12 for rounding.
void ExpectEncloses(const Eigen::VectorXd& radii, double r) {
  const Eigen::VectorXd grown = InflateEllipsoid(radii, r);
  std::mt19937 rng(3);
  std::normal_distribution<double> N(0.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    Eigen::VectorXd n(radii.size());
    for (int d = 0; d < n.size(); ++d) n[d] = N(rng);
    n.normalize();
    EXPECT_GE(EllipsoidSupport(grown, n), EllipsoidSupport(radii, n) + r - 1e-12)
        << "direction " << n.transpose();
  }
}

TEST(MpcInflationTest, EnclosesMinkowskiSumIn2dAnd3d) {
  ExpectEncloses(Eigen::Vector2d(0.5, 1.0), 0.6);
  ExpectEncloses(Eigen::Vector2d(10.0, 1.0), 1.0);
  ExpectEncloses(Eigen::Vector3d(2.0, 2.0, 3.0), 0.585);
  ExpectEncloses(Eigen::Vector3d(0.5, 1.0, 1.0), 2.0);
}

TEST(MpcInflationTest, PointsOfTheMinkowskiSumAreInside) {
  // Boundary points of E + B_r: x = Q n / sqrt(n'Qn) + r n for unit n (the support point).
  const Eigen::Vector3d a(1.0, 2.0, 0.7);
  const double r = 0.5;
  const Eigen::VectorXd grown = InflateEllipsoid(a, r);
  std::mt19937 rng(5);
  std::normal_distribution<double> N(0.0, 1.0);
  for (int i = 0; i < 5000; ++i) {
    Eigen::Vector3d n(N(rng), N(rng), N(rng));
    n.normalize();
    const Eigen::Vector3d q = a.array().square().matrix().asDiagonal() * n;
    const Eigen::Vector3d x = q / std::sqrt(n.dot(q)) + r * n;
    const double level = (x.array() / grown.array()).square().sum();
    EXPECT_LE(level, 1.0 + 1e-12);
  }
}

TEST(MpcInflationTest, AxisWiseInflationWouldNotBeConservative) {
  // The notes' counterexample: a = (10, 1), r = 1 at 45 degrees. The axis-wise a + r ellipse
  // misses part of E + B_r; the Minkowski bound does not.
  const Eigen::Vector2d a(10.0, 1.0);
  const Eigen::Vector2d n = Eigen::Vector2d(1, 1).normalized();
  const double needed = EllipsoidSupport(a, n) + 1.0;
  EXPECT_LT(EllipsoidSupport(Eigen::Vector2d(11.0, 2.0), n), needed);
  EXPECT_GE(EllipsoidSupport(InflateEllipsoid(a, 1.0), n), needed - 1e-12);
}

TEST(MpcInflationTest, BoundIsTightAlongTheAxesForABall) {
  // For a ball of radius a the Minkowski sum is the ball of radius a + r, and the optimal p
  // (= a / r) reproduces it exactly.
  const Eigen::VectorXd grown = InflateEllipsoid(Eigen::Vector3d(2.0, 2.0, 2.0), 0.5);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(grown[d], 2.5, 1e-6);
}

TEST(MpcInflationTest, HullBallsCoverTheCapsule) {
  HullSpec hull;  // 1.33 x 0.191
  hull.center_offset = 0.05;
  const double half = 0.5 * (hull.length - hull.diameter);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> along(-half, half);
  std::normal_distribution<double> N(0.0, 1.0);
  for (int balls : {1, 3, 5}) {
    const HullCover cover = CoverCapsule(hull, balls);
    ASSERT_EQ(static_cast<int>(cover.offsets.size()), balls);
    // Capsule surface points: a segment point plus d/2 in any direction (end caps included).
    for (int i = 0; i < 20000; ++i) {
      Eigen::Vector3d dir(N(rng), N(rng), N(rng));
      dir.normalize();
      const double s = i % 10 == 0 ? (i % 20 == 0 ? half : -half) : along(rng);
      const Eigen::Vector3d x =
          Eigen::Vector3d(hull.center_offset + s, 0, 0) + 0.5 * hull.diameter * dir;
      double best = 1e9;
      for (double o : cover.offsets) best = std::min(best, (x - Eigen::Vector3d(o, 0, 0)).norm());
      EXPECT_LE(best, cover.radius + 1e-12) << "balls " << balls;
    }
  }
  EXPECT_NEAR(CoverCapsule(hull, 1).radius, 0.5 * hull.length, 1e-12);
  EXPECT_NEAR(CoverCapsule(hull, 3).radius, half / 3 + 0.5 * hull.diameter, 1e-12);
  EXPECT_THROW(CoverCapsule(hull, 0), std::invalid_argument);
}

}  // namespace
}  // namespace auvsim
