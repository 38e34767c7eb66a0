#pragma once
// A measured vehicle state in a prediction model's coordinates (the paper's state order):
//   tracking_6dof [u v w p q r x y z phi theta psi], horizontal [u v r x y psi],
//   3d [u v w q r x y z theta psi]. The yaw is the last entry in every model, as measured.

#include <string>

#include <Eigen/Core>

#include "engine/common/types.h"

namespace auvsim {

// Throws std::runtime_error for an unknown model.
Eigen::VectorXd ModelStateOf(const std::string& mpc_model, const VehicleState& s);

}  // namespace auvsim
