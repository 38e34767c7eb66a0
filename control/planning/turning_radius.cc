#include "control/planning/turning_radius.h"

#include <cmath>
#include <stdexcept>

#include "engine/plant/plant.h"

namespace auvsim {

SteadyTurn MeasureSteadyTurn(const WorldSpec& spec) {
  EnvironmentSpec still_water = spec.environment;
  still_water.current = CurrentSpec();
  still_water.seabed_depth = kInf;
  Plant plant(spec.vehicle, still_water, spec.physics, 0);
  const ActuationSpec& a = spec.vehicle.actuation;
  Eigen::VectorXd command = Eigen::VectorXd::Zero(3);
  command << a.thrust.max, a.rudder.max, 0.0;
  plant.SetCommand(command);

  // Settle: until the yaw rate changes by less than 1e-4 rad/s over one second (at most 120 s).
  const int per_second = static_cast<int>(std::lround(spec.physics.rate));
  double last_r = plant.State().nu[5];
  for (int second = 0; second < 120; ++second) {
    plant.Advance(per_second);
    const double r = plant.State().nu[5];
    if (second >= 5 && std::abs(r - last_r) < 1e-4) break;
    last_r = r;
  }
  const double r = plant.State().nu[5];
  if (!(std::abs(r) > 1e-3)) {
    throw std::runtime_error("steady turn: the vehicle does not turn at full rudder (yaw rate " +
                             std::to_string(r) + " rad/s)");
  }

  // One full circle: horizontal path length over heading change.
  double length = 0.0, turned = 0.0;
  VehicleState before = plant.State();
  double time = 0.0;
  while (turned < 2 * M_PI && time < 600.0) {
    plant.Advance(1);
    const VehicleState now = plant.State();
    length +=
        std::hypot(now.position.x() - before.position.x(), now.position.y() - before.position.y());
    turned += std::abs(std::remainder(now.euler.z() - before.euler.z(), 2 * M_PI));
    time += plant.substep();
    before = now;
  }
  SteadyTurn turn;
  turn.radius = length / turned;
  turn.speed = length / time;
  turn.yaw_rate = turned / time;
  return turn;
}

}  // namespace auvsim
