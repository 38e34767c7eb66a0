#pragma once
// The vehicle's steady turning radius, the Dubins radius of the route planner
// (control/planning/route_planner.h), measured on the plant itself: the world's vehicle
// (coefficients, actuation limits, hull) runs in still water at full thrust and full rudder,
// stern planes at zero, from its initial state until the turn is steady (yaw rate settled), and
// the radius is the horizontal path length over the heading change of the next full circle,
// i.e. the mean radius of curvature of the steady turn. Running Prestero's equations rather
// than a linearised sway/yaw solve keeps the nonlinear cross-flow drag and the speed loss in
// the turn, which set the radius at full rudder.

#include "engine/spec/world_spec.h"

namespace auvsim {

struct SteadyTurn {
  double radius = 0.0;    // m, horizontal
  double speed = 0.0;     // m/s, horizontal ground speed in the turn
  double yaw_rate = 0.0;  // rad/s, magnitude
};

// Throws std::runtime_error when the vehicle does not settle into a turn (e.g. zero thrust or
// a rudder range of zero).
SteadyTurn MeasureSteadyTurn(const WorldSpec& spec);

}  // namespace auvsim
