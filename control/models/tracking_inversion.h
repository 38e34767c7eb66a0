#pragma once
// How the tracking model's inputs (body accelerations u', paper eq. 20-29) reach a fully
// actuated plant: tau = M u' - F(nu, eta) from the controller's nominal REMUS model (eq. 37),
// clamped to vehicle.actuation.tau_min/max. The MPC and GP residual training both use it, so
// the residual the GP learns is exactly what the MPC's inversion leaves.

#include <Eigen/Core>

#include "engine/common/types.h"
#include "engine/plant/remus100_model.h"

namespace auvsim {

struct WorldSpec;

class TrackingInversion {
 public:
  explicit TrackingInversion(const WorldSpec& spec);
  // The generalized force (size 6) commanding `acceleration` in measured state `s`.
  Eigen::VectorXd Command(const Vec6& acceleration, const VehicleState& s) const;

 private:
  Remus100Model model_;
  Vec6 tau_min_, tau_max_;
};

}  // namespace auvsim
