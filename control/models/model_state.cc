#include "control/models/model_state.h"

#include <stdexcept>

namespace auvsim {

Eigen::VectorXd ModelStateOf(const std::string& mpc_model, const VehicleState& s) {
  Eigen::VectorXd x;
  if (mpc_model == "tracking_6dof") {
    x = ToVec12(s);
  } else if (mpc_model == "horizontal") {
    x.resize(6);
    x << s.nu[0], s.nu[1], s.nu[5], s.position.x(), s.position.y(), s.euler.z();
  } else if (mpc_model == "3d") {
    x.resize(10);
    x << s.nu[0], s.nu[1], s.nu[2], s.nu[4], s.nu[5], s.position, s.euler.y(), s.euler.z();
  } else {
    throw std::runtime_error("unknown prediction model '" + mpc_model + "'");
  }
  return x;
}

}  // namespace auvsim
