// The soft state rows (control/mpc/soft_state_rows.h): which rows a configuration makes, their
// values (bounds relaxed to the measured state, the hull axis ends' depth under pitch) and their
// derivatives against central finite differences.

#include "control/mpc/soft_state_rows.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace auvsim {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kDepth = 2, kPitch = 3;

// Four states, finite bounds: state 0 both sides, state 1 below only; a seabed.
MpcConfig Config(bool soft) {
  MpcConfig c;
  c.state_min = (Eigen::VectorXd(4) << -1.0, 0.5, -kInfinity, -kInfinity).finished();
  c.state_max = (Eigen::VectorXd(4) << 2.0, kInfinity, kInfinity, kInfinity).finished();
  c.soft_state_bounds = soft;
  c.state_bound_penalty = 7.0;
  c.slack_penalty = 3.0;
  c.seabed_max_z = 10.0;
  c.hull_axis_ends = {-0.6, 0.4};
  return c;
}

TEST(SoftStateRows, HardBoundsAndNoSeabedMakeNoRows) {
  MpcConfig c = Config(false);
  c.seabed_max_z = kInfinity;
  EXPECT_EQ(SoftStateRows(c, kDepth, kPitch).size(), 0);
}

TEST(SoftStateRows, OneRowPerFiniteBoundAndOnePerAxisEnd) {
  const SoftStateRows rows(Config(true), kDepth, kPitch);
  ASSERT_EQ(rows.size(), 5);
  int seabed = 0;
  for (int r = 0; r < rows.size(); ++r) {
    seabed += rows.IsSeabed(r);
    EXPECT_EQ(rows.Penalty(r), rows.IsSeabed(r) ? 3.0 : 7.0);
  }
  EXPECT_EQ(seabed, 2);
  // A planar model (no z state) has no seabed rows; without pitch both ends are one row.
  EXPECT_EQ(SoftStateRows(Config(true), -1, -1).size(), 3);
  EXPECT_EQ(SoftStateRows(Config(true), kDepth, -1).size(), 4);
}

TEST(SoftStateRows, BoundRowsAreTheMarginToTheBoundRelaxedToTheMeasuredState) {
  const SoftStateRows rows(Config(true), kDepth, kPitch);
  const double x[4] = {1.5, 0.2, 0.0, 0.0};
  const Eigen::VectorXd inside = (Eigen::VectorXd(4) << 0, 1, 0, 0).finished();
  // Rows in state order: state 0 lower, state 0 upper, state 1 lower.
  EXPECT_DOUBLE_EQ(rows.Value(0, x, inside), 2.5);
  EXPECT_DOUBLE_EQ(rows.Value(1, x, inside), 0.5);
  EXPECT_DOUBLE_EQ(rows.Value(2, x, inside), -0.3);  // violated: the slack must carry 0.3
  // Measured below its bound, state 1 keeps that level allowed.
  const Eigen::VectorXd outside = (Eigen::VectorXd(4) << 0, 0.1, 0, 0).finished();
  EXPECT_DOUBLE_EQ(rows.Value(2, x, outside), 0.1);
}

TEST(SoftStateRows, SeabedRowsAreTheAxisEndsHeightAboveTheLimit) {
  const SoftStateRows rows(Config(true), kDepth, kPitch);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(4);
  // Nose down 0.3 rad (theta > 0 is nose up): the forward end (e = 0.4) sits at
  // z - 0.4 sin(theta), the aft end (e = -0.6) at z + 0.6 sin(theta).
  const double theta = -0.3;
  const double x[4] = {0.0, 0.0, 9.5, theta};
  EXPECT_NEAR(rows.Value(3, x, x0), 10.0 - (9.5 + 0.6 * std::sin(theta)), 1e-15);  // aft end
  EXPECT_NEAR(rows.Value(4, x, x0), 10.0 - (9.5 - 0.4 * std::sin(theta)), 1e-15);  // forward
  EXPECT_LT(rows.Value(4, x, x0), rows.Value(3, x, x0));  // nose down: the nose is lowest
}

TEST(SoftStateRows, DerivativesMatchFiniteDifferences) {
  const SoftStateRows rows(Config(true), kDepth, kPitch);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(4);
  const double h = 1e-6;
  double x[4] = {0.3, 0.9, 9.2, 0.25};
  for (int r = 0; r < rows.size(); ++r) {
    double gradient[2] = {0.0, 0.0};
    rows.Gradient(r, x, gradient);
    const std::vector<int>& states = rows.States(r);
    for (size_t a = 0; a < states.size(); ++a) {
      double xp[4], xm[4];
      std::copy(x, x + 4, xp);
      std::copy(x, x + 4, xm);
      xp[states[a]] += h;
      xm[states[a]] -= h;
      const double fd = (rows.Value(r, xp, x0) - rows.Value(r, xm, x0)) / (2 * h);
      EXPECT_NEAR(gradient[a], fd, 1e-8) << "row " << r << " state " << states[a];
    }
    // Only the pitch enters nonlinearly.
    double xp[4], xm[4];
    std::copy(x, x + 4, xp);
    std::copy(x, x + 4, xm);
    xp[kPitch] += 1e-4;
    xm[kPitch] -= 1e-4;
    const double fd2 =
        (rows.Value(r, xp, x0) - 2 * rows.Value(r, x, x0) + rows.Value(r, xm, x0)) / 1e-8;
    EXPECT_NEAR(rows.PitchCurvature(r, x), fd2, 1e-6) << "row " << r;
  }
  EXPECT_NE(rows.PitchCurvature(3, x), 0.0);
}

}  // namespace
}  // namespace auvsim
