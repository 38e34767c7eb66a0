// The planner's Dubins radius is the plant's steady full-rudder turn: measured by
// MeasureSteadyTurn (path length over heading change) it must match the circle the same vehicle
// draws in the closed loop, fitted independently to its recorded positions.

#include "control/planning/turning_radius.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

// Kasa's algebraic circle fit: x^2 + y^2 + D x + E y + F = 0 in the least-squares sense.
double FittedRadius(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a.row(i) << x[i], y[i], 1.0;
    b[i] = -(x[i] * x[i] + y[i] * y[i]);
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  return std::sqrt(c[0] * c[0] / 4 + c[1] * c[1] / 4 - c[2]);
}

TEST(SteadyTurn, RadiusMatchesTheCircleTheVehicleDrawsAtFullRudder) {
  const World world = CompileWorld(
      LoadWorldFile(std::string(AUVSIM_SOURCE_DIR) + "/worlds/planning/pillar_wall.yaml"));
  const SteadyTurn turn = MeasureSteadyTurn(world.spec);
  // Prestero's vehicle with the paper's 30 degree rudder turns on a few metres.
  EXPECT_GT(turn.radius, 2.0);
  EXPECT_LT(turn.radius, 8.0);
  EXPECT_NEAR(turn.speed / turn.yaw_rate, turn.radius, 1e-9 + 1e-6 * turn.radius);

  // The same vehicle in still water, open loop at full thrust and full rudder.
  const ActuationSpec& a = world.spec.vehicle.actuation;
  World open = world;
  open.spec.obstacles.clear();
  open.meshes.clear();
  open.spec.environment.current = CurrentSpec();
  open.spec.noise.measurement_variance = 0.0;
  open.spec.controller.kind = "open_loop";
  open.spec.mission.goal.reset();
  open.spec.mission.planner.kind = "none";
  Simulation sim(open, nullptr, SimulationOptions{.duration = 120.0});
  Eigen::VectorXd command(3);
  command << a.thrust.max, a.rudder.max, 0.0;
  std::vector<double> x, y;
  while (!sim.done()) {
    sim.Step(command);
    if (sim.time() > 60.0) {  // the turn has settled long before
      x.push_back(sim.state().position.x());
      y.push_back(sim.state().position.y());
    }
  }
  ASSERT_GT(x.size(), 100u);
  EXPECT_NEAR(FittedRadius(x, y), turn.radius, 0.02 * turn.radius);
}

TEST(SteadyTurn, NoThrustIsReported) {
  World world = CompileWorld(
      LoadWorldFile(std::string(AUVSIM_SOURCE_DIR) + "/worlds/planning/pillar_wall.yaml"));
  world.spec.vehicle.actuation.thrust.max = 0.0;
  world.spec.vehicle.actuation.thrust.min = 0.0;
  world.spec.vehicle.initial.u = 0.0;
  EXPECT_THROW(MeasureSteadyTurn(world.spec), std::runtime_error);
}

}  // namespace
}  // namespace auvsim
