// Soft state bounds and the seabed half-space in both solvers (MpcConfig::soft_state_bounds,
// seabed_max_z): the soft bounds are an exact penalty (a problem the hard bounds leave feasible
// keeps its solution), a problem the hard bounds make infeasible still solves and reports its
// slack, and the seabed rows keep a diving plan's hull above the limit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/models/three_d_model.h"
#include "control/mpc/mpc_nlp_impl.h"
#include "control/mpc/mpc_solver.h"
#include "tests/control/mpc/support/straight_run.h"

namespace auvsim {
namespace {

constexpr int kHorizon = 10;

IpoptSpec TightIpopt() {
  IpoptSpec options;
  options.tol = 1e-10;
  options.acceptable_tol = 1e-10;
  options.max_iter = 500;
  options.max_cpu_time = 100;
  return options;
}

// The straight run from 1.25 m/s, 0.5 m off the line: surge held below 1.27 m/s (the reference
// asks 1.5; unbounded, the plan reaches 1.285) and the yaw rate within 0.05 rad/s.
MpcConfig BoundedRun(bool soft) {
  MpcConfig c = StraightRunConfig(kHorizon, 0.2, 0.01);
  c.state_max[0] = 1.27;
  c.state_min[2] = -0.05;
  c.state_max[2] = 0.05;
  c.soft_state_bounds = soft;
  return c;
}

MpcParameters OffTheLine() {
  return StraightRunParameters(kHorizon, (Eigen::VectorXd(6) << 1.25, 0, 0, 0, 0.5, 0).finished(),
                               Eigen::VectorXd::Zero(2));
}

double StateDistance(const MpcNlpBase& a, const MpcNlpBase& b) {
  double d = 0.0;
  for (int k = 0; k <= kHorizon; ++k) {
    d = std::max(d, (a.SolutionState(k) - b.SolutionState(k)).lpNorm<Eigen::Infinity>());
  }
  return d;
}

double InputDistance(const MpcNlpBase& a, const MpcNlpBase& b) {
  double d = 0.0;
  for (int k = 0; k < kHorizon; ++k) {
    d = std::max(d, (a.SolutionInput(k) - b.SolutionInput(k)).lpNorm<Eigen::Infinity>());
  }
  return d;
}

// max over stages 1..p of state i.
double PlanMax(const MpcNlpBase& nlp, int i, double sign = 1.0) {
  double v = -kInf;
  for (int k = 1; k <= kHorizon; ++k) v = std::max(v, sign * nlp.SolutionState(k)[i]);
  return sign * v;
}

TEST(SoftStateBounds, AFeasibleProblemKeepsItsHardSolutionInBothSolvers) {
  MpcSolver hard(HorizontalNlp(BoundedRun(false)), TightIpopt());
  ASSERT_TRUE(hard.Solve(OffTheLine(), 1).ok);
  // The surge bound shapes the optimum: the plan rides on it.
  EXPECT_NEAR(PlanMax(hard.nlp(), 0), 1.27, 1e-6);

  // Thrust (N) is weakly determined (R 0.01 and 0.003 m/s per N and step): the optimum's inputs
  // carry the solvers' tolerance amplified, the states do not.
  MpcSolver soft(HorizontalNlp(BoundedRun(true)), TightIpopt());
  ASSERT_TRUE(soft.Solve(OffTheLine(), 1).ok);
  EXPECT_LE(StateDistance(soft.nlp(), hard.nlp()), 1e-6);
  EXPECT_LE(InputDistance(soft.nlp(), hard.nlp()), 1e-4);
  EXPECT_LE(soft.nlp().MaxStateSlack().bounds, 1e-7);

  MpcSolver sqp(HorizontalNlp(BoundedRun(true)), TightIpopt(), MpcSolverKind::kSqpRti);
  ASSERT_TRUE(sqp.Solve(OffTheLine(), 1).ok);  // cold: SQP steps to convergence
  EXPECT_LE(StateDistance(sqp.nlp(), hard.nlp()), 1e-5);
  EXPECT_LE(InputDistance(sqp.nlp(), hard.nlp()), 1e-3);

  // A penalty below the bounds' multipliers is no longer exact: the plan buys speed.
  MpcConfig cheap = BoundedRun(true);
  cheap.state_bound_penalty = 1e-3;
  MpcSolver inexact(HorizontalNlp(cheap), TightIpopt());
  ASSERT_TRUE(inexact.Solve(OffTheLine(), 1).ok);
  EXPECT_GT(PlanMax(inexact.nlp(), 0), 1.27 + 1e-3);
  EXPECT_GT(inexact.nlp().MaxStateSlack().bounds, 1e-3);
}

// Heading 0.3 rad off the line at 1 m/s with y held within 1 cm: the first step already drifts
// 3 cm sideways and the rudder cannot turn the vehicle that fast.
MpcConfig Corridor(bool soft) {
  MpcConfig c = StraightRunConfig(kHorizon, 0.2, 0.01);
  c.state_min[4] = -0.01;
  c.state_max[4] = 0.01;
  c.soft_state_bounds = soft;
  return c;
}

MpcParameters Askew() {
  return StraightRunParameters(kHorizon, (Eigen::VectorXd(6) << 1.0, 0, 0, 0, 0, 0.3).finished(),
                               Eigen::VectorXd::Zero(2));
}

TEST(SoftStateBounds, AnInfeasibleProblemSolvesWithSoftBoundsAndReportsTheSlack) {
  for (MpcSolverKind kind : {MpcSolverKind::kIpopt, MpcSolverKind::kSqpRti}) {
    SCOPED_TRACE(kind == MpcSolverKind::kIpopt ? "ipopt" : "sqp_rti");
    MpcSolver hard(HorizontalNlp(Corridor(false)), TightIpopt(), kind);
    EXPECT_FALSE(hard.Solve(Askew(), 1).ok);
    MpcSolver soft(HorizontalNlp(Corridor(true)), TightIpopt(), kind);
    const SolveOutcome out = soft.Solve(Askew(), 1);
    ASSERT_TRUE(out.ok) << out.status;
    const double slack = soft.nlp().MaxStateSlack().bounds;
    EXPECT_GT(slack, 0.01);
    // The slack is the plan's violation of the corridor.
    EXPECT_NEAR(PlanMax(soft.nlp(), 4) - 0.01, slack, 1e-6);
    EXPECT_EQ(soft.nlp().MaxStateSlack().seabed, 0.0);
  }
}

// The 3-D model (0.2 s steps) at 1.5 m/s, pitched down 0.3 rad with its nose 0.63 m above the
// limit the hull's axis ends must keep, asked to dive 3 m: the seabed rows stop the plan there.
MpcConfig Dive(double seabed_max_z) {
  MpcConfig c;
  c.horizon = kHorizon;
  c.Q = (Eigen::VectorXd(10) << 1, 1, 1, 1, 1, 0, 0, 10, 1, 1).finished();
  c.R = Eigen::VectorXd::Constant(3, 0.01);
  c.S = Eigen::VectorXd::Constant(3, 0.01);
  c.state_min = Eigen::VectorXd::Constant(10, -kInf);
  c.state_max = Eigen::VectorXd::Constant(10, kInf);
  c.input_min = (Eigen::VectorXd(3) << 0, -0.2374, -0.2374).finished();
  c.input_max = (Eigen::VectorXd(3) << 9, 0.2374, 0.2374).finished();
  c.seabed_max_z = seabed_max_z;
  c.hull_axis_ends = {-0.57, 0.57};
  return c;
}

MpcParameters DiveParameters() {
  MpcParameters p;
  p.x0 = (Eigen::VectorXd(10) << 1.5, 0, 0, 0, 0, 0, 0, 4.8, -0.3, 0).finished();
  p.u_prev = Eigen::VectorXd::Zero(3);
  p.x_ref.assign(kHorizon + 1,
                 (Eigen::VectorXd(10) << 1.5, 0, 0, 0, 0, 0, 0, 8.0, 0, 0).finished());
  p.obstacles.assign(kHorizon + 1, {});
  return p;
}

Ipopt::SmartPtr<MpcNlpBase> DiveNlp(const MpcConfig& config) {
  return new MpcNlp<ThreeDModel>(ThreeDModel(Remus100Coefficients{}, 0.2), config);
}

// The deepest point of the plan's hull axis (stages 1..p).
double DeepestAxisEnd(const MpcNlpBase& nlp) {
  double z = -kInf;
  for (int k = 1; k <= kHorizon; ++k) {
    const Eigen::VectorXd x = nlp.SolutionState(k);
    for (double e : {-0.57, 0.57}) z = std::max(z, x[7] - e * std::sin(x[8]));
  }
  return z;
}

TEST(SeabedHalfSpace, KeepsADivingPlansHullAboveTheLimitInBothSolvers) {
  MpcSolver free(DiveNlp(Dive(kInf)), TightIpopt());
  ASSERT_TRUE(free.Solve(DiveParameters(), 1).ok);
  EXPECT_GT(DeepestAxisEnd(free.nlp()), 5.6 + 0.05);  // without a seabed it dives past
  EXPECT_EQ(free.nlp().MaxStateSlack().seabed, 0.0);

  MpcSolver ipopt(DiveNlp(Dive(5.6)), TightIpopt());
  ASSERT_TRUE(ipopt.Solve(DiveParameters(), 1).ok);
  EXPECT_NEAR(DeepestAxisEnd(ipopt.nlp()), 5.6, 1e-6);  // at the limit, not beyond
  EXPECT_LE(ipopt.nlp().MaxStateSlack().seabed, 1e-7);

  // The Gauss-Newton QP leaves out the rows' sin(theta) curvature: the cold start's 20 SQP
  // steps converge linearly and stop short of Ipopt's optimum (measured 1.6e-4 away).
  MpcSolver sqp(DiveNlp(Dive(5.6)), TightIpopt(), MpcSolverKind::kSqpRti);
  ASSERT_TRUE(sqp.Solve(DiveParameters(), 1).ok);
  EXPECT_LE(StateDistance(sqp.nlp(), ipopt.nlp()), 1e-4);
  EXPECT_LE(InputDistance(sqp.nlp(), ipopt.nlp()), 1e-3);
  EXPECT_LE(DeepestAxisEnd(sqp.nlp()), 5.6 + 1e-4);
}

}  // namespace
}  // namespace auvsim
