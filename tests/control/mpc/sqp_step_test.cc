// The SQP real-time-iteration path of MpcSolver (controller.mpc.solver: sqp_rti) against Ipopt
// on the same NLP: SQP steps repeated to convergence reach Ipopt's optimum (a wrong
// linearization would converge elsewhere or not at all), and one warm step from the shifted plan
// lands near Ipopt's optimum of the next problem.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "control/models/horizontal_model.h"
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

// Worlds/paper/static_c's weights and bounds (position weight 10 towards a goal 60 m ahead,
// input weights 1e-3 and 1e-6, +-30 deg rudder), no obstacle, started 0.68 rad off the line of
// sight; after 5 s the vehicle runs straight along it. The large position costates make the
// dynamics' curvature dominate heading changes: a Gauss-Newton QP misses it and its full steps
// threw the rudder from bound to bound on every sample (issue 14); one warm step per control
// period must keep it smooth, as Ipopt's is.
TEST(SqpStep, WarmStepsTowardsAFarGoalKeepTheRudderOffItsBounds) {
  constexpr int kStaticHorizon = 15;
  constexpr double kRudder = 0.5235987756;
  MpcConfig c = StraightRunConfig(kStaticHorizon, kRudder, 1e-6);
  c.Q = (Eigen::VectorXd(6) << 1e-6, 1e-6, 1e-6, 10, 10, 0.1).finished();
  c.R = Eigen::VectorXd::Constant(2, 1e-3);
  c.input_max[0] = 4.4;
  c.state_min.head<3>() << 0, -0.9, -0.436332313;
  c.state_max.head<3>() << 2, 0.9, 0.436332313;
  const Eigen::Vector2d goal(49.0, 40.0);
  MpcParameters p =
      StraightRunParameters(kStaticHorizon, (Eigen::VectorXd(6) << 1.5, 0, 0, 0, 0, 0).finished(),
                            (Eigen::VectorXd(2) << 4.4, 0.0).finished());
  MpcSolver sqp(HorizontalNlp(c), IpoptSpec{}, MpcSolverKind::kSqpRti);
  const HorizontalModel plant(Remus100Coefficients{}, 0.1);
  double max_rudder = 0.0;
  for (int step = 0; step < 100; ++step) {
    const Eigen::Vector2d position(p.x0[3], p.x0[4]);
    for (Eigen::VectorXd& r : p.x_ref) {
      r.setZero();
      r.segment<2>(3) = goal;
      r[5] = std::atan2(goal.y() - position.y(), goal.x() - position.x());
    }
    const SolveOutcome out = sqp.Solve(p, 1);
    ASSERT_TRUE(out.ok) << "step " << step << ": " << out.status;
    p.u_prev = sqp.nlp().SolutionInput(0);
    Eigen::VectorXd next(6);
    plant.Step(p.x0.data(), p.u_prev.data(), next.data());
    p.x0 = next;
    if (step >= 50) max_rudder = std::max(max_rudder, std::abs(p.u_prev[1]));
  }
  EXPECT_LE(max_rudder, 0.1 * kRudder);
}

}  // namespace
}  // namespace auvsim
