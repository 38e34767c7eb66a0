#include "control/mpc/ipopt_linear_solver.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>

#include "control/mpc/mpc_controller.h"
#include "control/mpc/mpc_solver.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"
#include "tests/control/mpc/support/straight_run.h"

namespace auvsim {
namespace {

IpoptSpec Tight(const std::string& linear_solver) {
  IpoptSpec o;
  o.tol = 1e-10;
  o.acceptable_tol = 1e-10;
  o.max_iter = 200;
  o.linear_solver = linear_solver;
  return o;
}

// Ipopt converged tightly with either linear solver reaches the same optimum.
TEST(IpoptLinearSolver, LdltReachesMumpsSolutionOnAHorizontalProblem) {
  constexpr int kHorizon = 15;
  const MpcConfig config = StraightRunConfig(kHorizon, 0.2, 0.01);
  const MpcParameters parameters = StraightRunParameters(
      kHorizon, (Eigen::VectorXd(6) << 1.0, 0, 0, 0, 0.5, 0).finished(), Eigen::VectorXd::Zero(2));
  MpcSolver mumps(HorizontalNlp(config), Tight("mumps"));
  MpcSolver ldlt(HorizontalNlp(config), Tight("ldlt"));
  const SolveOutcome a = mumps.Solve(parameters, 1);
  const SolveOutcome b = ldlt.Solve(parameters, 1);
  ASSERT_TRUE(a.ok) << a.status;
  ASSERT_TRUE(b.ok) << b.status;
  for (int k = 0; k <= kHorizon; ++k) {
    EXPECT_LE((mumps.nlp().SolutionState(k) - ldlt.nlp().SolutionState(k)).norm(), 1e-7) << k;
    if (k < kHorizon) {
      EXPECT_LE((mumps.nlp().SolutionInput(k) - ldlt.nlp().SolutionInput(k)).norm(), 1e-7) << k;
    }
  }
}

// A world's closed loop; the simulation refers to the world, kept next to it.
struct Loop {
  explicit Loop(World w) : world(std::move(w)), simulation(world, MakeMpcController(world)) {}
  World world;
  Simulation simulation;
};

std::unique_ptr<Loop> MakeLoop(const std::string& world_file, const std::string& solver) {
  const LoadedWorld loaded = LoadWorldFile(std::string(AUVSIM_SOURCE_DIR) + "/" + world_file,
                                           {"controller.mpc.ipopt.linear_solver=" + solver});
  return std::make_unique<Loop>(CompileWorld(loaded));
}

// The closed loop of a shipped world, MUMPS against LDL^T: every control period's command
// agrees to well inside what the solve tolerance (tol 1e-5) lets it move.
void ExpectSameClosedLoop(const std::string& world_file, double seconds) {
  const std::unique_ptr<Loop> mumps_loop = MakeLoop(world_file, "mumps");
  const std::unique_ptr<Loop> ldlt_loop = MakeLoop(world_file, "ldlt");
  Simulation* mumps = &mumps_loop->simulation;
  Simulation* ldlt = &ldlt_loop->simulation;
  int steps = 0;
  while (mumps->time() < seconds) {
    mumps->Step();
    ldlt->Step();
    const Eigen::VectorXd& a = mumps->last_result().command;
    const Eigen::VectorXd& b = ldlt->last_result().command;
    ASSERT_EQ(a.size(), b.size());
    EXPECT_LE((a - b).lpNorm<Eigen::Infinity>(), 1e-4 * (1.0 + a.lpNorm<Eigen::Infinity>()))
        << world_file << " at t = " << mumps->time();
    ++steps;
  }
  EXPECT_GT(steps, 10);
  const auto m = mumps->Finish().controller_metrics.at("mpc");
  const auto l = ldlt->Finish().controller_metrics.at("mpc");
  EXPECT_EQ(m.at("failures"), 0.0);
  EXPECT_EQ(l.at("failures"), 0.0);
}

TEST(IpoptLinearSolver, LdltFollowsMumpsOnTheHorizontalPaperWorld) {
  ExpectSameClosedLoop("worlds/paper/static_c.yaml", 5.0);
}

TEST(IpoptLinearSolver, LdltFollowsMumpsOnTheSixDofTrackingWorld) {
  ExpectSameClosedLoop("worlds/paper/track_spiral_feasible.yaml", 5.0);
}

}  // namespace
}  // namespace auvsim
