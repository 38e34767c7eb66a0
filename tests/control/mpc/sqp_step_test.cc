// The SQP real-time-iteration path of MpcSolver (controller.mpc.solver: sqp_rti) against Ipopt
// on the same NLP: SQP steps repeated to convergence reach Ipopt's optimum (a wrong
// linearization would converge elsewhere or not at all), and one warm step from the shifted plan
// lands near Ipopt's optimum of the next problem.

#include <gtest/gtest.h>

#include <cmath>

#include "control/mpc/mpc_solver.h"
#include "tests/control/mpc/support/straight_run.h"

namespace auvsim {
namespace {

constexpr int kHorizon = 10;

// Straight run along x at 1.5 m/s with an ellipse on the path, slightly off the line so the
// avoidance side is unique, too close to be cleared within the horizon (the slack carries the
// rest, as in a tight turn); two hull balls, the CBF form with gamma 0.5.
MpcConfig Config() {
  MpcConfig c = StraightRunConfig(kHorizon, 0.4, 0.1);
  c.state_min[2] = -0.3;
  c.state_max[2] = 0.3;
  c.obstacle_slots = 1;
  c.ball_offsets = {-0.3, 0.3};
  c.cbf_gamma = 0.5;
  c.slack_penalty = 1e3;
  return c;
}

MpcParameters Parameters() {
  MpcParameters p =
      StraightRunParameters(kHorizon, (Eigen::VectorXd(6) << 1.5, 0, 0, 0, 0.0, 0).finished(),
                            (Eigen::VectorXd(2) << 2.0, 0.0).finished());
  StageObstacle o;
  o.enabled = true;
  o.planar = true;
  o.center = Vec3(2.0, 0.25, 0.0);
  o.radii = Vec3(0.5, 0.5, 1.0);
  p.obstacles.assign(kHorizon + 1, {o});
  p.slot_ids = {0};
  return p;
}

MpcSolver Solver(MpcSolverKind kind) {
  IpoptSpec options;
  options.tol = 1e-9;
  options.acceptable_tol = 1e-9;  // Ipopt's reference solved tightly, not to acceptable level
  options.max_iter = 500;
  options.max_cpu_time = 100;
  return MpcSolver(HorizontalNlp(Config()), options, kind);
}

double PlanDistance(const MpcNlpBase& a, const MpcNlpBase& b) {
  double d = 0.0;
  for (int k = 0; k <= kHorizon; ++k) {
    d = std::max(d, (a.SolutionState(k) - b.SolutionState(k)).lpNorm<Eigen::Infinity>());
    if (k < kHorizon) {
      d = std::max(d, (a.SolutionInput(k) - b.SolutionInput(k)).lpNorm<Eigen::Infinity>());
    }
  }
  return d;
}

TEST(SqpStep, ConvergedSqpStepsReachIpoptsOptimumWithAnActiveObstacle) {
  MpcSolver ipopt = Solver(MpcSolverKind::kIpopt);
  const SolveOutcome reference = ipopt.Solve(Parameters(), 1);
  ASSERT_TRUE(reference.ok) << reference.status;
  MpcSolver sqp = Solver(MpcSolverKind::kSqpRti);
  const SolveOutcome cold = sqp.Solve(Parameters(), 1);  // cold: SQP steps to convergence
  ASSERT_TRUE(cold.ok) << cold.status;
  EXPECT_FALSE(cold.warm);
  EXPECT_LE(PlanDistance(sqp.nlp(), ipopt.nlp()), 1e-4);
  // The obstacle shapes the optimum: without it the plan is a different one.
  MpcParameters free = Parameters();
  free.obstacles[0][0].enabled = false;
  for (auto& stage : free.obstacles) stage[0].enabled = false;
  MpcSolver unconstrained = Solver(MpcSolverKind::kIpopt);
  ASSERT_TRUE(unconstrained.Solve(free, 1).ok);
  EXPECT_GT(PlanDistance(unconstrained.nlp(), ipopt.nlp()), 0.05);
}

TEST(SqpStep, AWarmStepFromTheShiftedPlanLandsNearIpoptsNextOptimum) {
  MpcSolver ipopt = Solver(MpcSolverKind::kIpopt);
  MpcSolver sqp = Solver(MpcSolverKind::kSqpRti);
  ASSERT_TRUE(ipopt.Solve(Parameters(), 1).ok);
  ASSERT_TRUE(sqp.Solve(Parameters(), 1).ok);
  MpcParameters next = Parameters();
  next.x0 = ipopt.nlp().SolutionState(1);
  const SolveOutcome reference = ipopt.Solve(next, 1);
  ASSERT_TRUE(reference.ok) << reference.status;
  const SolveOutcome warm = sqp.Solve(next, 1);
  ASSERT_TRUE(warm.ok) << warm.status;
  EXPECT_TRUE(warm.warm);
  EXPECT_LE(PlanDistance(sqp.nlp(), ipopt.nlp()), 1e-2);
}

}  // namespace
}  // namespace auvsim
