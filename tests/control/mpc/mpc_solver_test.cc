#include "control/mpc/mpc_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/control/mpc/support/straight_run.h"

namespace auvsim {
namespace {

constexpr int kHorizon = 8;

// The straight run from 1 m/s surge, 0.5 m off the line; rudder within 0.2 rad.
MpcConfig Config() { return StraightRunConfig(kHorizon, 0.2, 0.01); }

MpcParameters Parameters() {
  return StraightRunParameters(kHorizon, (Eigen::VectorXd(6) << 1.0, 0, 0, 0, 0.5, 0).finished(),
                               Eigen::VectorXd::Zero(2));
}

MpcSolver Solver(const IpoptSpec& options = {}) {
  return MpcSolver(HorizontalNlp(Config()), options);
}

TEST(MpcSolver, SolvesASmallProblemFromAColdStart) {
  MpcSolver solver = Solver();
  const SolveOutcome out = solver.Solve(Parameters(), 1);
  EXPECT_TRUE(out.ok) << out.status;
  EXPECT_FALSE(out.warm);
  EXPECT_GT(out.iterations, 0);
  ASSERT_TRUE(solver.nlp().HasSolution());
  // Stage 0 is the measured state; the inputs respect their bounds and speed the vehicle up.
  EXPECT_TRUE(solver.nlp().SolutionState(0).isApprox(Parameters().x0));
  const Eigen::VectorXd u0 = solver.nlp().SolutionInput(0);
  EXPECT_GT(u0[0], 0.0);
  EXPECT_LE(u0[0], 9.0);
  EXPECT_LE(std::abs(u0[1]), 0.2 + 1e-8);
}

TEST(MpcSolver, WarmStartsFromTheShiftedPreviousSolution) {
  MpcSolver solver = Solver();
  const SolveOutcome cold = solver.Solve(Parameters(), 1);
  ASSERT_TRUE(cold.ok) << cold.status;
  const Eigen::VectorXd planned_stage1 = solver.nlp().SolutionState(1);
  // The next problem starts where the plan said the vehicle would be one step later.
  MpcParameters next = Parameters();
  next.x0 = planned_stage1;
  const SolveOutcome warm = solver.Solve(next, 1);
  EXPECT_TRUE(warm.ok) << warm.status;
  EXPECT_TRUE(warm.warm);
  EXPECT_LE(warm.iterations, cold.iterations);
}

TEST(MpcSolver, ReportsAStoppedSolveAsNotConverged) {
  IpoptSpec options;
  options.max_iter = 1;
  MpcSolver solver = Solver(options);
  const SolveOutcome out = solver.Solve(Parameters(), 1);
  EXPECT_FALSE(out.ok);
  EXPECT_EQ(out.iterations, 1);
  EXPECT_NE(out.status.find("maximum iterations"), std::string::npos) << out.status;
}

}  // namespace
}  // namespace auvsim
