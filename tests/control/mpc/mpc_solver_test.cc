#include "control/mpc/mpc_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "control/models/horizontal_model.h"
#include "control/mpc/mpc_nlp_impl.h"

namespace auvsim {
namespace {

constexpr int kHorizon = 8;

// The horizontal model asked to run straight along x at 1.5 m/s from rest near the line.
MpcConfig Config() {
  MpcConfig c;
  c.horizon = kHorizon;
  c.Q = (Eigen::VectorXd(6) << 10, 1, 1, 1, 1, 5).finished();
  c.R = Eigen::VectorXd::Constant(2, 0.01);
  c.S = Eigen::VectorXd::Constant(2, 0.01);
  c.state_min = Eigen::VectorXd::Constant(6, -kInf);
  c.state_max = Eigen::VectorXd::Constant(6, kInf);
  c.input_min = (Eigen::VectorXd(2) << 0, -0.2).finished();
  c.input_max = (Eigen::VectorXd(2) << 9, 0.2).finished();
  return c;
}

MpcParameters Parameters() {
  MpcParameters p;
  p.x0 = (Eigen::VectorXd(6) << 1.0, 0, 0, 0, 0.5, 0).finished();
  p.u_prev = Eigen::VectorXd::Zero(2);
  p.x_ref.assign(kHorizon + 1, (Eigen::VectorXd(6) << 1.5, 0, 0, 0, 0, 0).finished());
  for (int k = 0; k <= kHorizon; ++k) p.x_ref[k][3] = 1.5 * 0.1 * k;
  p.obstacles.assign(kHorizon + 1, {});
  return p;
}

MpcSolver Solver(const IpoptSpec& options = {}) {
  Ipopt::SmartPtr<MpcNlpBase> nlp =
      new MpcNlp<HorizontalModel>(HorizontalModel(Remus100Coefficients{}, 0.1), Config());
  return MpcSolver(nlp, options);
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
