// The MPC controller on the closed loop (engine/sim/simulation.h) with checks of its own:
// avoidance with the real hull (every sampled hull-surface point stays outside the
// uninflated obstacle), goal reached, tracking, and failure handling.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "control/mpc/mpc_controller.h"
#include "engine/record/csv_table.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

struct LoopResult {
  bool goal_reached = false;
  double goal_time = 0.0;
  double min_level = 1e9;  // min over hull points of the obstacle's normalized level (>1 outside)
  double mean_tracking_error = 0.0;
  std::map<std::string, double> mpc;
  std::vector<std::string> log;
  bool commands_finite = true;
  // solves.csv's columns: one row per control step that solved.
  std::vector<double> solve_ms, iterations, failed;
};

// Hull surface samples in body axes: capsule of the world's hull.
std::vector<Vec3> HullPoints(const HullSpec& hull) {
  std::vector<Vec3> pts;
  const double half = 0.5 * (hull.length - hull.diameter), r = 0.5 * hull.diameter;
  for (int i = 0; i <= 20; ++i) {
    const double s = -half + i * half / 10;
    for (int a = 0; a < 12; ++a) {
      const double ang = a * M_PI / 6;
      pts.emplace_back(hull.center_offset + s, r * std::cos(ang), r * std::sin(ang));
    }
  }
  pts.emplace_back(hull.center_offset + half + r, 0, 0);
  pts.emplace_back(hull.center_offset - half - r, 0, 0);
  return pts;
}

double ObstacleLevel(const ObstacleSpec& spec, const Vec3& p) {
  if (const auto* e = std::get_if<EllipsoidSpec>(&spec)) {
    return ((p - e->position).array() / e->radii.array()).square().sum();
  }
  const auto& c = std::get<CylinderSpec>(spec);
  if (std::abs(p.z() - c.position.z()) > 0.5 * c.height) return 1e9;
  const Eigen::Vector2d d = (p - c.position).head<2>();
  return (d.array() / c.radii.array()).square().sum();
}

LoopResult RunLoop(const std::string& yaml) {
  const LoadedWorld loaded = LoadWorldString(yaml, "closed_loop_test");
  const World world = CompileWorld(loaded);
  Simulation simulation(world, MakeMpcController(world));
  const std::vector<Vec3> hull = HullPoints(world.spec.vehicle.hull);
  LoopResult out;
  while (true) {
    const VehicleState& s = simulation.state();
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(s.euler.z(), Vec3::UnitZ()) *
                               Eigen::AngleAxisd(s.euler.y(), Vec3::UnitY()) *
                               Eigen::AngleAxisd(s.euler.x(), Vec3::UnitX()))
                                  .toRotationMatrix();
    for (const ObstacleSpec& o : world.spec.obstacles) {
      for (const Vec3& h : hull)
        out.min_level = std::min(out.min_level, ObstacleLevel(o, s.position + R * h));
    }
    if (simulation.done()) break;
    simulation.Step();
    out.commands_finite = out.commands_finite && simulation.last_result().command.allFinite();
  }
  const RunMetrics& metrics = simulation.Finish();
  EXPECT_TRUE(metrics.fault.empty()) << metrics.fault;
  out.goal_reached = metrics.goal_reached.value_or(false);
  out.goal_time = metrics.time_to_goal_s.value_or(0.0);
  out.mpc = metrics.controller_metrics.at("mpc");
  out.mean_tracking_error = metrics.tracking_error_mean_m.value_or(0.0);
  EXPECT_TRUE(simulation.solved());
  const CsvTable solves = CsvTable::Parse(simulation.solves_csv(), "solves.csv");
  out.solve_ms = solves.Numbers("solve_ms");
  out.iterations = solves.Numbers("iterations");
  out.failed = solves.Numbers("failed");
  std::istringstream log(simulation.log());
  for (std::string line; std::getline(log, line);) {
    if (line.find("mpc") != std::string::npos) out.log.push_back(line);  // the controller's
  }
  return out;
}

const char* kHorizontal = R"(
vehicle:
  coefficients: {B: 299.0}
  actuation:
    kind: underactuated
    thrust: {min: 0, max: 4.4}
    rudder: {min: -0.5236, max: 0.5236}
  initial: {x: 0, y: 0, z: 5, u: 1.5}
obstacles:
  - cylinder: {position: [15, 0.3, 5], radii: [1.0, 2.0], height: 10}
mission:
  duration: 45
  goal: {position: [30, 0, 5], tolerance: 1.0}
controller:
  kind: mpc
  period: 0.1
  mpc:
    model: horizontal
    horizon: 30
    Q: [1e-6, 1e-6, 1e-6, 10, 10, 0.1]
    R: [1e-3, 1e-3]
    S: [1e-6, 1e-6]
    input_min: [0, -0.5236]
    input_max: [4.4, 0.5236]
    state_min: [0, -0.9, -0.4363, -.inf, -.inf, -.inf]
    state_max: [2, 0.9, 0.4363, .inf, .inf, .inf]
    obstacle_selection: {mode: nearest, dir: 6}
    slack_penalty: 1e5
    cbf_gamma: 0.3
physics: {rate: 200}
)";

TEST(MpcClosedLoopTest, HorizontalAvoidsACylinderWithTheRealHullAndReachesTheGoal) {
  LoopResult r = RunLoop(kHorizontal);
  EXPECT_TRUE(r.goal_reached);
  EXPECT_GT(r.min_level, 1.0) << "a hull point entered the obstacle";
  EXPECT_TRUE(r.commands_finite);
  EXPECT_GT(r.mpc["solves"], 100);
  EXPECT_LE(r.mpc["failures"], 0.05 * r.mpc["solves"]);
  // solves.csv: a row per solve, its failures the ones counted, every solve took iterations.
  ASSERT_EQ(r.solve_ms.size(), static_cast<size_t>(r.mpc["solves"]));
  EXPECT_EQ(std::accumulate(r.failed.begin(), r.failed.end(), 0.0), r.mpc["failures"]);
  EXPECT_GT(*std::min_element(r.iterations.begin(), r.iterations.end()), 0.0);
  EXPECT_GT(*std::min_element(r.solve_ms.begin(), r.solve_ms.end()), 0.0);
  for (const auto& line : r.log) std::cout << line << "\n";
  std::cout << "goal at " << r.goal_time << " s, min level " << r.min_level << ", median "
            << r.mpc["solve_ms.median"] << " ms, failures " << r.mpc["failures"] << "\n";
}

// The same scenario with one Gauss-Newton SQP step per period on the structured QP solver
// (controller.mpc.solver: sqp_rti) instead of Ipopt to convergence.
TEST(MpcClosedLoopTest, SqpRtiAvoidsTheCylinderWithTheRealHullAndReachesTheGoal) {
  std::string yaml = kHorizontal;
  const std::string anchor = "    cbf_gamma: 0.3\n";
  yaml.replace(yaml.find(anchor), anchor.size(), anchor + "    solver: sqp_rti\n");
  LoopResult r = RunLoop(yaml);
  EXPECT_TRUE(r.goal_reached);
  EXPECT_GT(r.min_level, 1.0) << "a hull point entered the obstacle";
  EXPECT_TRUE(r.commands_finite);
  EXPECT_GT(r.mpc["solves"], 100);
  EXPECT_EQ(r.mpc["failures"], 0);
}

TEST(MpcClosedLoopTest, ThreeDModelAvoidsAnEllipsoidAndReachesADeeperGoal) {
  LoopResult r = RunLoop(R"(
vehicle:
  coefficients: {B: 299.0}  # neutral, as in worlds/paper/3d.base.yaml
  actuation:
    kind: underactuated
    thrust: {min: 0, max: 4.4}
    rudder: {min: -0.6109, max: 0.6109}
    stern: {min: -0.5236, max: 0.5236}
  initial: {x: 0, y: 0, z: 2, u: 1.5}
obstacles:
  - ellipsoid: {position: [14, 1, 6], radii: [2, 2, 2]}
mission:
  duration: 60
  goal: {position: [30, 2, 10], tolerance: 1.0}
controller:
  kind: mpc
  period: 0.2
  mpc:
    model: 3d
    horizon: 15
    Q: [1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 10, 10, 10, 0.1, 0.1]
    R: [1e-3, 1e-3, 1e-3]
    S: [1e-6, 1e-6, 1e-6]
    input_min: [0, -0.6109, -0.5236]
    input_max: [4.4, 0.6109, 0.5236]
    state_min: [0, -0.9, -0.9, -0.5236, -0.4363, -.inf, -.inf, -.inf, -1.3963, -.inf]
    state_max: [2, 0.9, 0.9, 0.5236, 0.4363, .inf, .inf, .inf, 1.3963, .inf]
    obstacle_selection: {mode: nearest, dir: 6}
    slack_penalty: 1e5
    cbf_gamma: 0.3
physics: {rate: 200}
)");
  EXPECT_TRUE(r.goal_reached);
  EXPECT_GT(r.min_level, 1.0);
  EXPECT_LE(r.mpc["failures"], 0.05 * r.mpc["solves"]);
  std::cout << "goal at " << r.goal_time << " s, min level " << r.min_level << ", median "
            << r.mpc["solve_ms.median"] << " ms, failures " << r.mpc["failures"] << "\n";
}

// A 40 s spiral-tracking world: the fully actuated vehicle and the tracking_6dof model with its
// weights; `initial`, `reference`, `mpc` (the solver, inputs and state bounds) and `extra`
// (top-level keys, e.g. noise) are each test's own.
std::string SpiralTrackingWorld(const std::string& initial, const std::string& reference,
                                const std::string& mpc, const std::string& extra = "") {
  return R"(
vehicle:
  actuation:
    kind: fully_actuated
    tau_min: [-500, -500, -500, -50, -100, -100]
    tau_max: [500, 500, 500, 50, 100, 100]
  initial: )" +
         initial + R"(
mission:
  duration: 40
  reference: )" +
         reference + R"(
  tracking_window_start: 20
controller:
  kind: mpc
  period: 0.1
  mpc:
    model: tracking_6dof
    horizon: 20
    Q: [1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 10, 10, 10, 1e-2, 1e-2, 10]
    R: [1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3]
    S: [1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2]
)" + mpc +
         extra + "physics: {rate: 200}\n";
}

TEST(MpcClosedLoopTest, Tracking6dofFollowsAFeasibleSpiral) {
  LoopResult r = RunLoop(
      SpiralTrackingWorld("{x: -9.115943, y: 7.803454, z: 5, psi: -2.278760}",
                          "{kind: spiral, radius: 10, omega: 0.1, phase: 15, climb: 0.04, z0: 5}",
                          R"(    input_min: [-4.4, -0.4363, -0.4363, -0.05, -0.5236, -0.5236]
    input_max: [4.4, 0.4363, 0.4363, 0.05, 0.5236, 0.5236]
    state_min: [0, -0.5, -0.5, -0.3491, -0.5236, -0.5236, -.inf, -.inf, -.inf, -.inf, -1.3963, -.inf]
    state_max: [1.55, 0.5, 0.5, 0.3491, 0.5236, 0.5236, .inf, .inf, .inf, .inf, 1.3963, .inf]
)"));
  // A 1 m/s reference within the bounds, braking allowed (worlds/paper/track_spiral_feasible.yaml:
  // eq. 55a's u'_min = 0 would forbid slowing down). The nominal model equals the plant, so the
  // inversion is exact up to the zero-order hold: that world measures 0.003 m mean error after
  // 20 s; 0.05 m leaves room for solver tolerance (the paper's MPC reports 0.227 m).
  EXPECT_LT(r.mean_tracking_error, 0.05);
  EXPECT_LE(r.mpc["failures"], 0.05 * r.mpc["solves"]);
  std::cout << "mean error " << r.mean_tracking_error << " m, median " << r.mpc["solve_ms.median"]
            << " ms, failures " << r.mpc["failures"] << "\n";
}

// worlds/paper/track_spiral.yaml's first 40 s with sqp_rti: a 2 m/s reference beyond the
// u <= 1.55 m/s bound with u' >= 0 (no braking), measured speed above the bound (the noise and
// the hold), where most QPs hit their iteration limit degenerate but at a feasible step. Those
// steps are taken as inexact solves (MpcNlp::SqpStep); rejecting them applied the stored plan
// until it ran out and diverged: 35.2 m mean error, 356 of 400 solves failed.
// One noise seed's error is a draw from a wide spread, and rounding re-draws it: the same source
// gave 2.13 m on one machine and 2.75 m on another at seed 1 (code picked by the CPU's features,
// glibc's exp among them, rounds differently).
// Measured on this world over noise seeds 1-20 (`auvsim run` of it, `--seed N`): sqp_rti
// 2.06-6.59 m, mean 3.89, 0-41 of 400 solves failed; Ipopt (max_iter 200, as the paper world)
// 1.98-7.99 m, mean 3.17, none failed. So the test runs six seeds and keeps the single-seed
// test's bounds on them: the mean error within 1.5x Ipopt's mean on the same six (2.80 m, so
// 4.20 m), and at most 5 % of all their solves failed (48 of 2400 here; the diverging loop lost
// 356 of 400). The margin is thin: sqp_rti's 3.59 m here is one standard error of a six-seed mean
// (0.60 m, from the 20 seeds' sd 1.46 m) below the bound, its 20-seed mean 3.89 m half of one, so
// a change that re-draws the rounding may need more seeds rather than a wider bound.
TEST(MpcClosedLoopTest, SqpRtiFollowsThePaperExactSpiralNearIpoptsError) {
  constexpr int kSeeds = 6;
  constexpr double kIpoptMeanError = 2.80;  // m, seeds 1-6 with Ipopt, the same world and span
  double error_sum = 0.0, failures = 0.0, solves = 0.0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    LoopResult r = RunLoop(SpiralTrackingWorld(
        "{x: 35, y: 0, z: 0, psi: 1.570796327}",
        "{kind: spiral, radius: 10, omega: 0.2, phase: 15, climb: 0.08, z0: 5}",
        R"(    solver: sqp_rti
    input_min: [0, -0.436332313, -0.436332313, -0.05, -0.5235987756, -0.5235987756]
    input_max: [4.4, 0.436332313, 0.436332313, 0.05, 0.5235987756, 0.5235987756]
    state_min: [0, -0.5, -0.5, -0.3490658504, -0.5235987756, -0.5235987756, -.inf, -.inf, -.inf, -.inf, -1.396263402, -.inf]
    state_max: [1.55, 0.5, 0.5, 0.3490658504, 0.5235987756, 0.5235987756, .inf, .inf, .inf, .inf, 1.396263402, .inf]
)",
        "noise: {measurement_variance: 1e-5, seed: " + std::to_string(seed) + "}\n"));
    error_sum += r.mean_tracking_error;
    failures += r.mpc["failures"];
    solves += r.mpc["solves"];
    EXPECT_GT(r.mpc["inexact"], 0.0) << "seed " << seed;  // the degenerate QPs still occur
    std::cout << "seed " << seed << ": mean error " << r.mean_tracking_error << " m, failures "
              << r.mpc["failures"] << ", inexact " << r.mpc["inexact"] << " of " << r.mpc["solves"]
              << "\n";
  }
  EXPECT_LT(error_sum / kSeeds, 1.5 * kIpoptMeanError);
  EXPECT_LE(failures, 0.05 * solves);
}

TEST(MpcClosedLoopTest, FailedSolvesAreCountedLoggedAndNeverCrash) {
  std::string yaml = kHorizontal;
  yaml.replace(yaml.find("duration: 45"), 12, "duration: 3");
  yaml += "    ipopt: {max_iter: 1}\n";
  yaml.replace(yaml.find("physics: {rate: 200}\n"), 21, "");
  yaml += "physics: {rate: 200}\n";
  LoopResult r = RunLoop(yaml);
  // One iteration never converges: each solve is either a failure (previous plan applied) or
  // stopped at a feasible iterate; both are counted and logged.
  EXPECT_TRUE(r.commands_finite);
  EXPECT_EQ(r.mpc["failures"] + r.mpc["inexact"], r.mpc["solves"]);
  EXPECT_GT(r.mpc["solves"], 0);
  ASSERT_EQ(r.failed.size(), static_cast<size_t>(r.mpc["solves"]));
  EXPECT_EQ(std::accumulate(r.failed.begin(), r.failed.end(), 0.0), r.mpc["failures"]);
  EXPECT_EQ(*std::max_element(r.iterations.begin(), r.iterations.end()), 1.0);
  ASSERT_EQ(r.log.size(), static_cast<size_t>(r.mpc["solves"]));
  for (const std::string& line : r.log)
    EXPECT_NE(line.find("mpc solve"), std::string::npos) << line;
}

}  // namespace
}  // namespace auvsim
