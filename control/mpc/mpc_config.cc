#include "control/mpc/mpc_config.h"

#include <algorithm>
#include <cmath>

#include "engine/common/assert.h"

namespace auvsim {

MpcConfig MpcConfigFromSpec(const WorldSpec& spec, const ObstacleLayout& obstacles) {
  const MpcSpec& mpc = spec.controller.mpc;
  const PredictionModelInfo& model = InfoOf(mpc.model);
  const int nx = model.states(), nu = model.inputs();
  AUVSIM_ASSERT(mpc.Q.size() == nx && mpc.R.size() == nu && mpc.S.size() == nu,
                "the loader sized controller.mpc.Q/R/S for the prediction model");
  MpcConfig config;
  config.horizon = mpc.horizon;
  config.Q = mpc.Q;
  config.R = mpc.R;
  config.S = mpc.S;
  config.state_min = mpc.state_min.size() ? mpc.state_min : Eigen::VectorXd::Constant(nx, -kInf);
  config.state_max = mpc.state_max.size() ? mpc.state_max : Eigen::VectorXd::Constant(nx, kInf);

  // Input bounds: the MPC's, intersected with the actuators' for thrust and fins.
  Eigen::VectorXd umin(nu), umax(nu);
  if (!model.InputBoundsFromActuators()) {
    umin = mpc.input_min;
    umax = mpc.input_max;
  } else {
    const ActuationSpec& a = spec.vehicle.actuation;
    const LimitSpec limits[] = {a.thrust, a.rudder, a.stern};
    for (int i = 0; i < nu; ++i) {
      umin[i] = limits[i].min;
      umax[i] = limits[i].max;
      if (mpc.input_min.size()) umin[i] = std::max(umin[i], mpc.input_min[i]);
      if (mpc.input_max.size()) umax[i] = std::min(umax[i], mpc.input_max[i]);
    }
  }
  AUVSIM_ASSERT(umin.size() == nu && umax.size() == nu && (umin.array() <= umax.array()).all(),
                "the loader checked that the MPC input bounds leave some input");
  config.input_min = umin;
  config.input_max = umax;
  config.cbf_gamma = mpc.cbf_gamma;
  config.slack_penalty = mpc.slack_penalty;
  config.soft_state_bounds = mpc.state_bounds.kind == "soft";
  config.state_bound_penalty = mpc.state_bounds.penalty;
  if (std::isfinite(spec.environment.seabed_depth)) {
    const HullSpec& hull = spec.vehicle.hull;
    const double radius = 0.5 * hull.diameter;
    const double half_axis = std::max(0.0, 0.5 * hull.length - radius);
    config.seabed_max_z = spec.environment.seabed_depth - radius - mpc.safety_margin;
    config.hull_axis_ends = {hull.center_offset - half_axis, hull.center_offset + half_axis};
  }
  config.obstacle_slots = obstacles.slots;
  config.ball_offsets = obstacles.ball_offsets;
  return config;
}

}  // namespace auvsim
