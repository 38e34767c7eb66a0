#include "control/qp/riccati_ipm.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <random>

#include "tests/control/qp/support/ocp_qp_ipopt.h"

namespace auvsim {
namespace {

// A random stage-structured QP shaped like the MPC's subproblem: stable-ish dynamics, a convex
// stage cost with cross terms, input boxes, general state rows, and (optionally) per-stage soft
// slacks: extra inputs outside the dynamics with an L1 + L2 cost and s >= 0. The rows are
// built around a feasible rollout, so the QP is feasible; the cost pulls away from it, so some
// rows are active at the optimum.
OcpQp RandomQp(unsigned seed, int nx, int nu, int horizon, int slacks) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  auto random = [&](int r, int c) -> Eigen::MatrixXd {
    Eigen::MatrixXd m(r, c);
    for (double& v : m.reshaped()) v = uni(rng);
    return m;
  };
  OcpQp qp;
  qp.x0 = random(nx, 1);
  Eigen::VectorXd x = qp.x0;
  for (int k = 0; k <= horizon; ++k) {
    const bool last = k == horizon;
    const int ns = last ? 0 : slacks;
    const int m = last ? 0 : nu + ns;  // inputs: controls, then slacks
    const int general = 2;
    const int rows = last ? general : 2 * nu + ns + general;
    OcpQpStage s = OcpQpStage::Zero(nx, m, rows, last);
    const Eigen::MatrixXd l = random(nx + nu, nx + nu);
    Eigen::MatrixXd h =
        l * l.transpose() / (nx + nu) + 0.1 * Eigen::MatrixXd::Identity(nx + nu, nx + nu);
    s.Q = h.topLeftCorner(nx, nx);
    s.q = 3.0 * random(nx, 1);
    if (!last) {
      s.S.topRows(nu) = h.bottomLeftCorner(nu, nx);
      s.R.topLeftCorner(nu, nu) = h.bottomRightCorner(nu, nu);
      for (int i = 0; i < ns; ++i) {
        s.R(nu + i, nu + i) = 2.0;  // L2 slack weight
        s.r[nu + i] = 5.0;          // L1 slack weight
      }
      s.r.head(nu) = 3.0 * random(nu, 1);
      s.A = Eigen::MatrixXd::Identity(nx, nx) + 0.2 * random(nx, nx);
      s.B.leftCols(nu) = random(nx, nu);
      s.b = 0.1 * random(nx, 1);
    }
    // Feasible reference point: a random input inside the boxes, the rollout's state.
    const Eigen::VectorXd u_feasible = 0.4 * random(nu, 1);
    int row = 0;
    if (!last) {
      for (int i = 0; i < nu; ++i) {
        s.D(row, i) = 1.0;
        s.d[row++] = -0.5;  // u >= -0.5
        s.D(row, i) = -1.0;
        s.d[row++] = -0.5;  // u <= 0.5
      }
      for (int i = 0; i < ns; ++i) {
        s.D(row, nu + i) = 1.0;
        s.d[row++] = 0.0;  // s >= 0
      }
    }
    Eigen::VectorXd u = Eigen::VectorXd::Zero(m);
    if (!last) u.head(nu) = u_feasible;
    for (int i = 0; i < general; ++i, ++row) {
      s.C.row(row) = random(1, nx);
      if (!last) s.D.row(row).head(nu) = random(1, nu);
      if (i < ns) s.D(row, nu + i) = 1.0;  // softened by slack i
      s.d[row] = s.C.row(row).dot(x) + s.D.row(row).dot(u) - 0.2 * std::abs(uni(rng));
    }
    if (!last) x = s.A * x + s.B * u + s.b;
    qp.stages.push_back(s);
  }
  return qp;
}

int ActiveRows(const OcpQp& qp, const OcpQpIterate& w) {
  int active = 0;
  for (int k = 0; k <= qp.horizon(); ++k) {
    const OcpQpStage& s = qp.stages[k];
    const Eigen::VectorXd g = s.C * w.x[k] + s.D * w.u[k] - s.d;
    for (int i = 0; i < g.size(); ++i) active += std::abs(g[i]) < 1e-7;
  }
  return active;
}

double PrimalDistance(const OcpQpIterate& a, const OcpQpIterate& b) {
  double d = 0.0;
  for (size_t k = 0; k < a.x.size(); ++k) {
    d = std::max(d, (a.x[k] - b.x[k]).lpNorm<Eigen::Infinity>());
    if (a.u[k].size()) d = std::max(d, (a.u[k] - b.u[k]).lpNorm<Eigen::Infinity>());
  }
  return d;
}

bool AllFinite(const OcpQpIterate& w) {
  for (size_t k = 0; k < w.x.size(); ++k) {
    if (!w.x[k].allFinite() || !w.u[k].allFinite() || !w.lambda[k].allFinite()) return false;
  }
  return true;
}

// Our solution of `qp` against Ipopt's: the primal distance within `primal_tolerance`, the
// objective to 1e-8 relative, every KKT residual within `kkt_tolerance`. Returns ours.
QpResult ExpectMatchesIpopt(const OcpQp& qp, double primal_tolerance, double kkt_tolerance) {
  const QpResult ours = RiccatiIpm().Solve(qp);
  EXPECT_TRUE(ours.ok()) << QpStatusName(ours.status) << ": " << ours.message;
  if (!ours.ok()) return ours;
  const testing::IpoptQpSolution reference = testing::SolveWithIpopt(qp);
  EXPECT_TRUE(reference.ok) << reference.status;
  if (!reference.ok) return ours;
  EXPECT_LE(PrimalDistance(ours.solution, reference.primal), primal_tolerance);
  EXPECT_NEAR(testing::QpObjective(qp, ours.solution), reference.objective,
              1e-8 * (1.0 + std::abs(reference.objective)));
  const KktResiduals r = ComputeKktResiduals(qp, ours.solution);
  EXPECT_LE(r.Max(), kkt_tolerance) << "stationarity " << r.stationarity << " dynamics "
                                    << r.dynamics << " complementarity " << r.complementarity;
  // The solver's termination measures come from its own residuals (no second evaluation of the
  // stage products): they must be ComputeKktResiduals' at the returned point, to rounding.
  double scale = 1.0;  // the cost data's largest entry
  auto largest = [](const auto& m) { return m.size() > 0 ? m.cwiseAbs().maxCoeff() : 0.0; };
  for (const OcpQpStage& stage : qp.stages) {
    scale =
        std::max({scale, largest(stage.Q), largest(stage.R), largest(stage.q), largest(stage.r)});
  }
  const double rounding = 1e-12 * scale;
  EXPECT_NEAR(ours.residuals.stationarity, r.stationarity, rounding);
  EXPECT_NEAR(ours.residuals.dynamics, r.dynamics, rounding);
  EXPECT_NEAR(ours.residuals.inequality, r.inequality, rounding);
  EXPECT_NEAR(ours.residuals.dual, r.dual, rounding);
  EXPECT_NEAR(ours.residuals.complementarity, r.complementarity, rounding);
  return ours;
}

TEST(RiccatiIpm, MatchesIpoptOnRandomStageStructuredQps) {
  struct Shape {
    int nx, nu, horizon, slacks;
  };
  int active_total = 0;
  for (const Shape& shape : {Shape{4, 2, 10, 0}, Shape{6, 2, 15, 2}, Shape{8, 3, 20, 1}}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      SCOPED_TRACE("nx " + std::to_string(shape.nx) + " seed " + std::to_string(seed));
      const OcpQp qp = RandomQp(seed, shape.nx, shape.nu, shape.horizon, shape.slacks);
      const QpResult ours = ExpectMatchesIpopt(qp, 1e-8, 1e-8);
      if (ours.ok()) active_total += ActiveRows(qp, ours.solution);
    }
  }
  // The comparison means something only if inequality rows bind at the optima.
  EXPECT_GE(active_total, 12);
}

// The MPC's soft constraints: slack penalties (slack_penalty 1e5: L1 weight rho, L2 weight
// 2 rho) five orders above the rest of the cost, so that a softened row's multiplier at the
// optimum is of that size too. Multipliers started at one took up to 23 iterations on these
// QPs (about 25 on the MPC's); started at the data's scale, 14 (about 12).
TEST(RiccatiIpm, LargeSlackPenaltiesSolveToIpoptsSolutionInFewIterations) {
  int iterations = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    OcpQp qp = RandomQp(seed, 6, 2, 15, 2);
    for (int k = 0; k < qp.horizon(); ++k) {
      for (int i = 0; i < 2; ++i) {
        qp.stages[k].R(2 + i, 2 + i) = 2e5;
        qp.stages[k].r[2 + i] = 1e5;
      }
    }
    // The stopping test is relative to the data's scale (2e5 here): the primal solution is
    // good to about 1e-7 against Ipopt's, the objective to 1e-9 (ours the lower).
    const QpResult ours = ExpectMatchesIpopt(qp, 1e-6, 1e-9 * 2e5);
    iterations = std::max(iterations, ours.iterations);
  }
  EXPECT_LE(iterations, 20);
}

// The MPC's QP shapes (soft-constraint slacks: inputs outside the dynamics with a diagonal cost,
// each softening one row and bounded below by its own) solved with the slacks eliminated from
// the Riccati recursion and with every input in it: the same QP, so the same iterates up to
// rounding and the same iteration count.
TEST(RiccatiIpm, SlackEliminationMatchesTheUnreducedSolve) {
  struct Shape {
    int nx, nu, horizon, slacks;
  };
  RiccatiIpmOptions unreduced_options;
  unreduced_options.eliminate_slacks = false;
  for (const Shape& shape : {Shape{6, 2, 15, 2}, Shape{8, 3, 20, 1}, Shape{10, 3, 10, 2}}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      SCOPED_TRACE("nx " + std::to_string(shape.nx) + " seed " + std::to_string(seed));
      OcpQp qp = RandomQp(seed, shape.nx, shape.nu, shape.horizon, shape.slacks);
      if (seed % 2 == 0) {  // the MPC's penalty scale (slack_penalty 1e5, L2 weight 2e5)
        for (int k = 0; k < qp.horizon(); ++k) {
          for (int i = 0; i < shape.slacks; ++i) {
            qp.stages[k].R(shape.nu + i, shape.nu + i) = 2e5;
            qp.stages[k].r[shape.nu + i] = 1e5;
          }
        }
      }
      const QpResult reduced = RiccatiIpm().Solve(qp);
      const QpResult unreduced = RiccatiIpm(unreduced_options).Solve(qp);
      ASSERT_TRUE(reduced.ok()) << reduced.message;
      ASSERT_TRUE(unreduced.ok()) << unreduced.message;
      EXPECT_EQ(reduced.eliminated_slacks, shape.horizon * shape.slacks);
      EXPECT_EQ(unreduced.eliminated_slacks, 0);
      EXPECT_EQ(reduced.iterations, unreduced.iterations);
      // With the penalties the stopping test is relative to their scale (2e5): two solves stop
      // within that of the solution, here up to 1.3e-8 apart (the comparison with Ipopt above
      // holds to 1e-6); without them, within 3e-10.
      const bool penalized = seed % 2 == 0;
      EXPECT_LE(PrimalDistance(reduced.solution, unreduced.solution), penalized ? 1e-7 : 1e-9);
      // Before the barrier weights spread over many orders, the iterates are the same to
      // rounding, penalties or not.
      RiccatiIpmOptions early_options, early_unreduced_options = unreduced_options;
      early_options.max_iterations = early_unreduced_options.max_iterations = 4;
      const QpResult early = RiccatiIpm(early_options).Solve(qp);
      const QpResult early_unreduced = RiccatiIpm(early_unreduced_options).Solve(qp);
      EXPECT_LE(PrimalDistance(early.solution, early_unreduced.solution), 1e-12);
      double dual = 0.0;
      for (int k = 0; k <= qp.horizon(); ++k) {
        dual = std::max(
            dual,
            (reduced.solution.lambda[k] - unreduced.solution.lambda[k]).lpNorm<Eigen::Infinity>());
      }
      EXPECT_LE(dual, 1e-9 * (penalized ? 2e5 : 5.0));
    }
  }
}

// Slacks the elimination must leave in the recursion next to ones it takes: a slack softening
// two rows, a slack with a cost coupling, a slack entering the dynamics; and a slack sharing its
// row with a kept one, a slack with an upper bound (two rows of its own), which it takes. The
// solution is still Ipopt's.
TEST(RiccatiIpm, SlackEliminationKeepsSlacksItCannotTake) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const int nx = 6, nu = 2, slacks = 4, horizon = 12;
    // Slacks 0 and 1 soften the two general rows (the last two), slacks 2 and 3 only bounded.
    OcpQp qp = RandomQp(seed, nx, nu, horizon, slacks);
    for (int k = 0; k < horizon; ++k) {
      OcpQpStage& s = qp.stages[k];
      const int rows = s.rows();
      // Slack 0 softens the last row too (zero at the feasible point): two shared rows, kept;
      // slack 1 then shares its row with a kept input only: taken.
      s.D(rows - 1, nu + 0) = 1.0;
      // Slack 2 gets an upper bound s <= 3, a second row of its own: taken.
      s.C.conservativeResize(rows + 1, Eigen::NoChange);
      s.D.conservativeResize(rows + 1, Eigen::NoChange);
      s.d.conservativeResize(rows + 1);
      s.C.row(rows).setZero();
      s.D.row(rows).setZero();
      s.D(rows, nu + 2) = -1.0;
      s.d[rows] = -3.0;
      // Slack 3 is coupled to control 0 in the cost: kept.
      s.R(nu + 3, 0) = s.R(0, nu + 3) = 0.1;
    }
    // At one stage, slack 2 enters the dynamics: kept there.
    qp.stages[4].B(0, nu + 2) = 0.3;
    const QpResult ours = ExpectMatchesIpopt(qp, 1e-8, 1e-8);
    EXPECT_EQ(ours.eliminated_slacks, 2 * horizon - 1);
    RiccatiIpmOptions unreduced_options;
    unreduced_options.eliminate_slacks = false;
    const QpResult unreduced = RiccatiIpm(unreduced_options).Solve(qp);
    ASSERT_TRUE(unreduced.ok()) << unreduced.message;
    EXPECT_LE(PrimalDistance(ours.solution, unreduced.solution), 1e-9);
  }
}

// One solver, its workspace reused across QPs of different horizons, state and input sizes
// and row counts (growing and shrinking): every solve equals a fresh solver's, bit for bit.
TEST(RiccatiIpm, WorkspaceReuseAcrossQpsOfDifferentSizesChangesNoSolution) {
  struct Shape {
    int nx, nu, horizon, slacks;
  };
  const RiccatiIpm reused;
  // (8, 2) and (13, 3) run on the compile-time sized kernels, the others on run-time sized ones.
  const Shape shapes[] = {{6, 2, 15, 2}, {4, 2, 10, 0},  {8, 2, 15, 2},
                          {8, 3, 20, 1}, {13, 3, 10, 1}, {6, 2, 15, 2},
                          {8, 2, 12, 3}, {10, 3, 8, 2},  {4, 2, 10, 0}};
  unsigned seed = 1;
  for (const Shape& shape : shapes) {
    SCOPED_TRACE("nx " + std::to_string(shape.nx) + " horizon " + std::to_string(shape.horizon));
    const OcpQp qp = RandomQp(seed++, shape.nx, shape.nu, shape.horizon, shape.slacks);
    const QpResult again = reused.Solve(qp);
    const QpResult fresh = RiccatiIpm().Solve(qp);
    ASSERT_TRUE(fresh.ok()) << fresh.message;
    EXPECT_EQ(again.status, fresh.status);
    EXPECT_EQ(again.iterations, fresh.iterations);
    ASSERT_EQ(again.solution.x.size(), fresh.solution.x.size());
    for (size_t k = 0; k < fresh.solution.x.size(); ++k) {
      EXPECT_EQ(again.solution.x[k], fresh.solution.x[k]) << "stage " << k;
      EXPECT_EQ(again.solution.u[k], fresh.solution.u[k]) << "stage " << k;
      EXPECT_EQ(again.solution.lambda[k], fresh.solution.lambda[k]) << "stage " << k;
      if (k > 0) {
        EXPECT_EQ(again.solution.pi[k], fresh.solution.pi[k]) << "stage " << k;
      }
    }
  }
  // A failed solve leaves nothing behind either.
  OcpQp infeasible = RandomQp(3, 4, 2, 6, 0);
  infeasible.stages[2].d[0] = infeasible.stages[2].d[1] = 0.5;
  EXPECT_EQ(reused.Solve(infeasible).status, QpStatus::kInfeasible);
  const OcpQp qp = RandomQp(9, 6, 2, 15, 2);
  EXPECT_EQ(reused.Solve(qp).solution.u[3], RiccatiIpm().Solve(qp).solution.u[3]);
}

double DualDistance(const OcpQpIterate& a, const OcpQpIterate& b) {
  double d = 0.0;
  for (size_t k = 0; k < a.lambda.size(); ++k) {
    d = std::max(d, (a.lambda[k] - b.lambda[k]).lpNorm<Eigen::Infinity>());
    if (k > 0) d = std::max(d, (a.pi[k] - b.pi[k]).lpNorm<Eigen::Infinity>());
  }
  return d;
}

// Every block size with compile-time sized kernels, solved with them and with the run-time
// sized ones: the same arithmetic in another order, so the same iterates to rounding while the
// barrier weights are moderate (three iterations, 1e-12), with and without the MPC's penalties.
// Solved to convergence with the penalties (the MPC's regime), the same iteration count and
// solution to 1e-9, and Ipopt's. (Without them, about one random QP in 30 of these shapes ends
// with a spurious "not convex" near convergence, at whichever iteration rounding decides: the
// Schur complements lose definiteness as the weights spread, before this change too; see
// MatchesIpoptOnRandomStageStructuredQps for the converged unpenalized comparison.)
TEST(RiccatiIpm, FixedSizeKernelsMatchTheRunTimeSizedOnesOnEverySupportedSize) {
  for (const RiccatiBlockSizes& sizes : kFixedRiccatiSizes) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      for (const bool penalized : {false, true}) {
        SCOPED_TRACE("nx " + std::to_string(sizes.states) + " nu " + std::to_string(sizes.inputs) +
                     " seed " + std::to_string(seed) + (penalized ? " penalized" : ""));
        const int slacks = 1 + seed % 2;
        OcpQp qp = RandomQp(seed, sizes.states, sizes.inputs, 10, slacks);
        if (penalized) {  // slack_penalty 1e5 (L2 weight 2e5)
          for (int k = 0; k < qp.horizon(); ++k) {
            for (int i = 0; i < slacks; ++i) {
              qp.stages[k].R(sizes.inputs + i, sizes.inputs + i) = 2e5;
              qp.stages[k].r[sizes.inputs + i] = 1e5;
            }
          }
        }
        const double scale = penalized ? 2e5 : 5.0;
        for (const int max_iterations : {3, 50}) {
          if (max_iterations == 50 && !penalized) continue;
          RiccatiIpmOptions fixed_options, run_time_options;
          run_time_options.fixed_size_kernels = false;
          fixed_options.max_iterations = run_time_options.max_iterations = max_iterations;
          const QpResult fixed = RiccatiIpm(fixed_options).Solve(qp);
          const QpResult reference = RiccatiIpm(run_time_options).Solve(qp);
          EXPECT_TRUE(fixed.fixed_size_kernels);
          EXPECT_FALSE(reference.fixed_size_kernels);
          EXPECT_EQ(fixed.status, reference.status);
          EXPECT_EQ(fixed.iterations, reference.iterations);
          EXPECT_EQ(fixed.eliminated_slacks, 10 * slacks);
          const double tolerance = max_iterations == 3 ? 1e-12 : 1e-9;
          EXPECT_LE(PrimalDistance(fixed.solution, reference.solution), tolerance);
          EXPECT_LE(DualDistance(fixed.solution, reference.solution), tolerance * scale);
        }
        // Against Ipopt as in LargeSlackPenaltiesSolveToIpoptsSolutionInFewIterations; with up to
        // 18 states Ipopt's own solution is good to a few 1e-6 at this scale.
        if (penalized) ExpectMatchesIpopt(qp, 1e-5, 1e-9 * 2e5);
      }
    }
  }
}

// Block sizes without compile-time kernels fall back to the run-time sized ones and still solve
// the QP: a state size beyond the largest fixed one, a fixed state size with another input
// count, and a fixed size at every stage but one that keeps a slack in the recursion (it enters
// the dynamics there).
TEST(RiccatiIpm, OtherBlockSizesFallBackToRunTimeSizedKernels) {
  for (unsigned seed = 1; seed <= 2; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const OcpQp large = RandomQp(seed, 20, 3, 8, 1);
    const QpResult large_result = ExpectMatchesIpopt(large, 1e-8, 1e-8);
    EXPECT_FALSE(large_result.fixed_size_kernels);
    const OcpQp other_inputs = RandomQp(seed, 8, 3, 12, 1);
    EXPECT_FALSE(ExpectMatchesIpopt(other_inputs, 1e-8, 1e-8).fixed_size_kernels);
    OcpQp uneven = RandomQp(seed, 8, 2, 12, 2);
    EXPECT_TRUE(RiccatiIpm().Solve(uneven).fixed_size_kernels);
    uneven.stages[5].B(0, 3) = 0.3;
    const QpResult uneven_result = ExpectMatchesIpopt(uneven, 1e-8, 1e-8);
    EXPECT_FALSE(uneven_result.fixed_size_kernels);
    EXPECT_EQ(uneven_result.eliminated_slacks, 12 * 2 - 1);
  }
}

TEST(RiccatiIpm, EqualityOnlyQpMatchesTheDenseKktSolveInOneNewtonStep) {
  OcpQp qp = RandomQp(7, 4, 2, 8, 0);
  for (OcpQpStage& s : qp.stages) {
    s.C.resize(0, s.nx());
    s.D.resize(0, s.nu());
    s.d.resize(0);
  }
  const QpResult ours = RiccatiIpm().Solve(qp);
  ASSERT_TRUE(ours.ok()) << ours.message;
  EXPECT_EQ(ours.iterations, 1);
  // Dense KKT: [H E'; E 0] [z; nu] = [-g; e] over z = [x_1..x_N, u_0..u_{N-1}].
  const int n = qp.horizon(), nx = 4, nu = 2;
  const int vars = n * nx + n * nu, eqs = n * nx;
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(vars + eqs, vars + eqs);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(vars + eqs);
  auto xi = [&](int k) { return (k - 1) * nx; };  // x_k, k >= 1
  auto ui = [&](int k) { return n * nx + k * nu; };
  for (int k = 0; k <= n; ++k) {
    const OcpQpStage& s = qp.stages[k];
    if (k > 0) {
      kkt.block(xi(k), xi(k), nx, nx) += s.Q;
      rhs.segment(xi(k), nx) -= s.q;
    }
    if (k < n) {
      kkt.block(ui(k), ui(k), nu, nu) += s.R;
      rhs.segment(ui(k), nu) -= s.r + s.S * qp.x0 * (k == 0);
      if (k > 0) {
        kkt.block(ui(k), xi(k), nu, nx) += s.S;
        kkt.block(xi(k), ui(k), nx, nu) += s.S.transpose();
      }
      // x_{k+1} - A x_k - B u_k = b (+ A x0 at k = 0)
      const int e = vars + k * nx;
      kkt.block(e, xi(k + 1), nx, nx) += Eigen::MatrixXd::Identity(nx, nx);
      kkt.block(xi(k + 1), e, nx, nx) += Eigen::MatrixXd::Identity(nx, nx);
      kkt.block(e, ui(k), nx, nu) -= s.B;
      kkt.block(ui(k), e, nu, nx) -= s.B.transpose();
      if (k > 0) {
        kkt.block(e, xi(k), nx, nx) -= s.A;
        kkt.block(xi(k), e, nx, nx) -= s.A.transpose();
      }
      rhs.segment(e, nx) =
          s.b + (k == 0 ? Eigen::VectorXd(s.A * qp.x0) : Eigen::VectorXd::Zero(nx));
    }
  }
  const Eigen::VectorXd z = kkt.fullPivLu().solve(rhs);
  double d = 0.0;
  for (int k = 1; k <= n; ++k) {
    d = std::max(d, (ours.solution.x[k] - z.segment(xi(k), nx)).lpNorm<Eigen::Infinity>());
  }
  for (int k = 0; k < n; ++k) {
    d = std::max(d, (ours.solution.u[k] - z.segment(ui(k), nu)).lpNorm<Eigen::Infinity>());
  }
  EXPECT_LE(d, 1e-10);
}

// `qp` with its gradients and row offsets moved by up to `size` (relative to one): the next
// control period's QP, for a warm start from this one's solution.
OcpQp Neighbour(const OcpQp& qp, unsigned seed, double size) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-size, size);
  OcpQp out = qp;
  for (OcpQpStage& s : out.stages) {
    for (double& v : s.q) v += uni(rng);
    for (double& v : s.r) v += uni(rng);
    for (double& v : s.d) v += uni(rng);
  }
  return out;
}

QpStart StartFrom(const QpResult& r) { return QpStart{{}, r.slack, r.solution.lambda}; }

// Iterations over random QPs of three shapes, cold and warm from a neighbour's solution (the
// neighbour's data moved by `distance`), and warm from each QP's own solution; each warm solve
// reaches the cold one's solution.
struct WarmStartIterations {
  int cold = 0, warm = 0, own = 0;
};
WarmStartIterations SolveFromNeighbours(double distance) {
  struct Shape {
    int nx, nu, horizon, slacks;
  };
  WarmStartIterations out;
  for (const Shape& shape : {Shape{4, 2, 10, 0}, Shape{6, 2, 15, 2}, Shape{8, 3, 20, 1}}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      SCOPED_TRACE("nx " + std::to_string(shape.nx) + " seed " + std::to_string(seed));
      const OcpQp previous = RandomQp(seed, shape.nx, shape.nu, shape.horizon, shape.slacks);
      const OcpQp qp = Neighbour(previous, 100 + seed, distance);
      const RiccatiIpm solver;
      const QpResult before = solver.Solve(previous);
      const QpResult cold = solver.Solve(qp);
      EXPECT_TRUE(before.ok() && cold.ok()) << before.message << cold.message;
      if (!before.ok() || !cold.ok()) continue;
      const QpStart start = StartFrom(before);
      const QpResult warm = solver.Solve(qp, &start);
      EXPECT_TRUE(warm.ok()) << warm.message << " " << warm.warm_start;
      EXPECT_TRUE(warm.warm_started) << warm.warm_start;
      EXPECT_TRUE(warm.warm_start.empty()) << warm.warm_start;
      EXPECT_LE(PrimalDistance(warm.solution, cold.solution), 1e-7);
      EXPECT_LE(ComputeKktResiduals(qp, warm.solution).Max(), 1e-8);
      // From the QP's own solution only the safeguard's duality measure is left to reduce.
      const QpStart own = StartFrom(cold);
      const QpResult again = solver.Solve(qp, &own);
      EXPECT_TRUE(again.ok()) << again.message;
      EXPECT_LE(PrimalDistance(again.solution, cold.solution), 1e-7);
      out.cold += cold.iterations;
      out.warm += warm.iterations;
      out.own += again.iterations;
    }
  }
  return out;
}

// Measured (12 QPs): data moved by 0.01, cold 120, warm 81, own 55 iterations; by 0.05, cold
// 125, warm 112: the saving shrinks as the neighbour moves away.
TEST(RiccatiIpm, WarmStartFromANeighbouringQpsSolutionReachesTheSameSolutionInFewerIterations) {
  const WarmStartIterations near = SolveFromNeighbours(0.01);
  EXPECT_LT(near.warm, 0.8 * near.cold) << "warm " << near.warm << " cold " << near.cold;
  EXPECT_LT(near.own, 0.5 * near.cold) << "own " << near.own << " cold " << near.cold;
  const WarmStartIterations farther = SolveFromNeighbours(0.05);
  EXPECT_LT(farther.warm, farther.cold) << "warm " << farther.warm << " cold " << farther.cold;
}

TEST(RiccatiIpm, BadWarmStartsAreSafeguardedOrRejectedAndNeverGiveNaN) {
  const OcpQp qp = RandomQp(7, 6, 2, 12, 2);
  const RiccatiIpm solver;
  const QpResult cold = solver.Solve(qp);
  ASSERT_TRUE(cold.ok()) << cold.message;
  auto expect_solved = [&](const QpStart& start, bool used, const std::string& why) {
    const QpResult r = solver.Solve(qp, &start);
    EXPECT_TRUE(r.ok()) << QpStatusName(r.status) << ": " << r.message;
    EXPECT_EQ(r.warm_started, used);
    EXPECT_NE(r.warm_start.find(why), std::string::npos) << r.warm_start;
    EXPECT_TRUE(AllFinite(r.solution));
    EXPECT_LE(PrimalDistance(r.solution, cold.solution), 1e-7);
    EXPECT_LE(ComputeKktResiduals(qp, r.solution).Max(), 1e-8);
  };
  const QpStart good = StartFrom(cold);
  // Safeguarded: zero slacks and multipliers, negative ones, multipliers far too large.
  QpStart zero = good, negative = good, huge = good;
  for (size_t k = 0; k < good.slack.size(); ++k) {
    zero.slack[k].setZero();
    zero.lambda[k].setZero();
    negative.slack[k].setConstant(-1.0);
    negative.lambda[k].setConstant(-5.0);
    huge.lambda[k].setConstant(1e12);
  }
  expect_solved(zero, true, "");
  expect_solved(negative, true, "");
  {
    // Multipliers 1e12: the warm solve may stall (then the cold start's solve is returned, and
    // says so); either way the solution is the QP's.
    const QpResult r = solver.Solve(qp, &huge);
    EXPECT_TRUE(r.ok()) << QpStatusName(r.status) << ": " << r.message;
    EXPECT_EQ(r.warm_started, r.warm_start.empty()) << r.warm_start;
    EXPECT_TRUE(AllFinite(r.solution));
    EXPECT_LE(PrimalDistance(r.solution, cold.solution), 1e-7);
  }
  // Rejected with the reason: the solve runs from the cold start.
  QpStart short_slack = good;
  short_slack.slack[2].conservativeResize(short_slack.slack[2].size() - 1);
  expect_solved(short_slack, false, "warm start rejected: slack size at stage 2");
  QpStart few_stages = good;
  few_stages.lambda.pop_back();
  expect_solved(few_stages, false, "multiplier stages for the QP's 13");
  QpStart wrong_inputs = good;
  wrong_inputs.u.assign(qp.stages.size(), Eigen::VectorXd::Zero(1));
  expect_solved(wrong_inputs, false, "input size at stage 0");
  QpStart not_finite = good;
  not_finite.lambda[1][0] = std::numeric_limits<double>::quiet_NaN();
  expect_solved(not_finite, false, "non-finite entry at stage 1");
}

TEST(RiccatiIpm, ContradictoryBoundsAreReportedInfeasibleWithFiniteIterates) {
  OcpQp qp = RandomQp(3, 4, 2, 6, 0);
  // u_0[0] >= 0.5 and u_0[0] <= -0.5 at stage 2.
  qp.stages[2].d[0] = 0.5;
  qp.stages[2].d[1] = 0.5;
  const QpResult r = RiccatiIpm().Solve(qp);
  EXPECT_EQ(r.status, QpStatus::kInfeasible) << QpStatusName(r.status) << ": " << r.message;
  EXPECT_FALSE(r.message.empty());
  EXPECT_TRUE(AllFinite(r.solution));
}

TEST(RiccatiIpm, DegenerateQpWithDuplicateRowsAndNoInputCostSolves) {
  OcpQp qp = RandomQp(5, 4, 2, 8, 0);
  for (int k = 0; k < qp.horizon(); ++k) {
    OcpQpStage& s = qp.stages[k];
    // A linear program in u (only the boxes keep it bounded), every row written twice.
    s.R.setZero();
    s.S.setZero();
    const int rows = s.rows();
    s.C.conservativeResize(2 * rows, Eigen::NoChange);
    s.D.conservativeResize(2 * rows, Eigen::NoChange);
    s.d.conservativeResize(2 * rows);
    s.C.bottomRows(rows) = s.C.topRows(rows);
    s.D.bottomRows(rows) = s.D.topRows(rows);
    s.d.tail(rows) = s.d.head(rows);
  }
  const QpResult ours = RiccatiIpm().Solve(qp);
  ASSERT_TRUE(ours.ok()) << QpStatusName(ours.status) << ": " << ours.message;
  EXPECT_LE(ComputeKktResiduals(qp, ours.solution).Max(), 1e-8);
  const testing::IpoptQpSolution reference = testing::SolveWithIpopt(qp);
  ASSERT_TRUE(reference.ok) << reference.status;
  EXPECT_NEAR(testing::QpObjective(qp, ours.solution), reference.objective,
              1e-7 * (1.0 + std::abs(reference.objective)));
}

TEST(RiccatiIpm, ConcaveInputCostIsReportedNotConvex) {
  OcpQp qp = RandomQp(4, 4, 2, 6, 0);
  qp.stages[3].R = -10.0 * Eigen::MatrixXd::Identity(2, 2);
  qp.stages[3].S.setZero();
  const QpResult r = RiccatiIpm().Solve(qp);
  EXPECT_EQ(r.status, QpStatus::kNotConvex) << QpStatusName(r.status);
  EXPECT_NE(r.message.find("stage 3"), std::string::npos) << r.message;
  EXPECT_TRUE(AllFinite(r.solution));
}

// The cost-only convexity check decides a status and nothing else: skipped, a convex QP's
// solve is the same bit for bit; a cost concave enough that the barrier weights do not make up
// for it is still reported, at the first iteration's factorization.
TEST(RiccatiIpm, SkippingTheConvexityCheckChangesNoConvexSolve) {
  RiccatiIpmOptions unchecked;
  unchecked.check_convexity = false;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const OcpQp qp = RandomQp(seed, 8, 2, 15, seed % 3);
    const QpResult checked = RiccatiIpm().Solve(qp);
    const QpResult skipped = RiccatiIpm(unchecked).Solve(qp);
    ASSERT_TRUE(checked.ok()) << checked.message;
    EXPECT_EQ(skipped.status, checked.status);
    EXPECT_EQ(skipped.iterations, checked.iterations);
    for (size_t k = 0; k < checked.solution.x.size(); ++k) {
      EXPECT_EQ(skipped.solution.x[k], checked.solution.x[k]) << "seed " << seed << " stage " << k;
      EXPECT_EQ(skipped.solution.u[k], checked.solution.u[k]) << "seed " << seed << " stage " << k;
      EXPECT_EQ(skipped.solution.lambda[k], checked.solution.lambda[k]) << "stage " << k;
    }
  }
  OcpQp concave = RandomQp(4, 4, 2, 6, 0);
  concave.stages[3].R = -1e6 * Eigen::MatrixXd::Identity(2, 2);
  concave.stages[3].S.setZero();
  const QpResult r = RiccatiIpm(unchecked).Solve(concave);
  EXPECT_EQ(r.status, QpStatus::kNotConvex) << QpStatusName(r.status);
  EXPECT_TRUE(AllFinite(r.solution));
}

TEST(RiccatiIpm, MalformedQpsAreRejectedWithTheStageAndBlock) {
  OcpQp qp = RandomQp(2, 4, 2, 5, 0);
  qp.stages[2].q[1] = std::numeric_limits<double>::quiet_NaN();
  QpResult r = RiccatiIpm().Solve(qp);
  EXPECT_EQ(r.status, QpStatus::kInvalidInput);
  EXPECT_EQ(r.message, "stage 2: q is not finite");

  qp = RandomQp(2, 4, 2, 5, 0);
  qp.stages[0].A(1, 2) = -std::numeric_limits<double>::infinity();
  r = RiccatiIpm().Solve(qp);
  EXPECT_EQ(r.status, QpStatus::kInvalidInput);
  EXPECT_EQ(r.message, "stage 0: A is not finite");

  qp = RandomQp(2, 4, 2, 5, 0);
  qp.stages[1].B.resize(4, 3);
  qp.stages[1].B.setZero();
  r = RiccatiIpm().Solve(qp);
  EXPECT_EQ(r.status, QpStatus::kInvalidInput);
  EXPECT_EQ(r.message, "stage 1: B is 4x3, expected 4x2");
}

}  // namespace
}  // namespace auvsim
