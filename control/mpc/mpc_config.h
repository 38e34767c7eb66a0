#pragma once
// The MPC problem's fixed configuration from the world spec: horizon, weights, state bounds
// (empty = unconstrained; hard or soft), input bounds (the model's inputs that are actuator
// commands are also held inside the actuator limits), the obstacle constraint layout and the
// seabed half-space (the hull's axis ends, kept hull radius + safety margin above a seabed). The
// spec was validated by the loader (sizes match the prediction model); this only translates.

#include <vector>

#include "control/mpc/mpc_problem.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

// How many obstacle constraints each stage holds and where the hull-cover balls sit.
struct ObstacleLayout {
  int slots = 0;
  std::vector<double> ball_offsets;  // along body x from the CB (m)
};

MpcConfig MpcConfigFromSpec(const WorldSpec& spec, const ObstacleLayout& obstacles);

}  // namespace auvsim
