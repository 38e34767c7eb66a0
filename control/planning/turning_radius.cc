#include "control/planning/turning_radius.h"

#include <cmath>
#include <stdexcept>

#include "engine/sim/simulation.h"
#include "engine/world/world.h"

namespace auvsim {

SteadyTurn MeasureSteadyTurn(const WorldSpec& spec) {
  // The world's vehicle alone in still water, commanded every substep (a period of one substep),
  // so the circle below is measured at the plant's own resolution.
  World still_water;
  still_water.spec.vehicle = spec.vehicle;
  still_water.spec.physics = spec.physics;
  still_water.spec.environment = spec.environment;
  still_water.spec.environment.current = CurrentSpec();
  still_water.spec.environment.seabed_depth = kInf;
  still_water.spec.controller.period = 1.0 / spec.physics.rate;
  constexpr double kSettleLimit = 120.0, kCircleLimit = 600.0;  // s
  still_water.spec.mission.duration = kSettleLimit + kCircleLimit + 1.0;
  SimulationOptions options;
  options.record = false;
  Simulation sim(still_water, nullptr, options);
  sim.Reset(0);
  const ActuationSpec& a = spec.vehicle.actuation;
  Eigen::VectorXd command = Eigen::VectorXd::Zero(3);
  command << a.thrust.max, a.rudder.max, 0.0;
  const auto step = [&] {
    sim.Step(command);
    if (sim.done()) throw std::runtime_error("steady turn: the plant stopped: " + sim.log());
  };

  // Settle: until the yaw rate changes by less than 1e-4 rad/s over one second (at most 120 s).
  const int per_second = static_cast<int>(std::lround(spec.physics.rate));
  double last_r = sim.state().nu[5];
  for (int second = 0; second < kSettleLimit; ++second) {
    for (int i = 0; i < per_second; ++i) step();
    const double r = sim.state().nu[5];
    if (second >= 5 && std::abs(r - last_r) < 1e-4) break;
    last_r = r;
  }
  const double r = sim.state().nu[5];
  if (!(std::abs(r) > 1e-3)) {
    throw std::runtime_error("steady turn: the vehicle does not turn at full rudder (yaw rate " +
                             std::to_string(r) + " rad/s)");
  }

  // One full circle: horizontal path length over heading change.
  double length = 0.0, turned = 0.0;
  VehicleState before = sim.state();
  double time = 0.0;
  while (turned < 2 * M_PI && time < kCircleLimit) {
    step();
    const VehicleState now = sim.state();
    length +=
        std::hypot(now.position.x() - before.position.x(), now.position.y() - before.position.y());
    turned += std::abs(std::remainder(now.euler.z() - before.euler.z(), 2 * M_PI));
    time += still_water.spec.controller.period;
    before = now;
  }
  SteadyTurn turn;
  turn.radius = length / turned;
  turn.speed = length / time;
  turn.yaw_rate = turned / time;
  return turn;
}

}  // namespace auvsim
