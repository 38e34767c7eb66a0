#include "control/mpc/mpc_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <ctime>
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

// After its first solve the solver re-solves on Ipopt's kept structure (ReOptimizeTNLP); a
// cold solve there must give what a fresh solver gives, from the new measurement.
TEST(MpcSolver, ASolveOnTheKeptStructureMatchesAFreshSolver) {
  MpcSolver reused = Solver();
  ASSERT_TRUE(reused.Solve(Parameters(), 1).ok);
  MpcParameters next = Parameters();
  next.x0[4] = -0.3;  // the other side of the line
  const SolveOutcome again = reused.Solve(next, 0);
  MpcSolver fresh = Solver();
  const SolveOutcome first = fresh.Solve(next, 0);
  ASSERT_TRUE(again.ok) << again.status;
  ASSERT_TRUE(first.ok) << first.status;
  EXPECT_EQ(again.iterations, first.iterations);
  EXPECT_TRUE(reused.nlp().SolutionState(0).isApprox(next.x0));
  for (int k = 0; k < kHorizon; ++k) {
    EXPECT_LT((reused.nlp().SolutionInput(k) - fresh.nlp().SolutionInput(k)).norm(), 1e-6) << k;
  }
}

// Ipopt 3.11 counts max_cpu_time from when its data was built, which the kept structure keeps:
// each solve must still get its own budget, however much CPU the process spent before.
TEST(MpcSolver, EachSolveGetsItsOwnCpuBudgetOnTheKeptStructure) {
  IpoptSpec options;
  options.max_cpu_time = 0.05;
  MpcSolver solver = Solver(options);
  ASSERT_TRUE(solver.Solve(Parameters(), 1).ok);
  const std::clock_t start = std::clock();
  volatile double sink = 0.0;
  while (std::clock() - start < CLOCKS_PER_SEC / 5) sink = sink + 1.0;  // 0.2 s of CPU
  const SolveOutcome later = solver.Solve(Parameters(), 0);
  EXPECT_TRUE(later.ok) << later.status;
  EXPECT_GT(later.iterations, 0);
}

}  // namespace
}  // namespace auvsim
