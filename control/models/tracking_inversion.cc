#include "control/models/tracking_inversion.h"

#include "control/models/model_coefficients.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

TrackingInversion::TrackingInversion(const WorldSpec& spec)
    : model_(NominalCoefficients(spec), spec.environment.water_density,
             spec.vehicle.actuation.propeller_torque),
      tau_min_(spec.vehicle.actuation.tau_min),
      tau_max_(spec.vehicle.actuation.tau_max) {}

Eigen::VectorXd TrackingInversion::Command(const Vec6& acceleration, const VehicleState& s) const {
  // The controller does not know the current: F is evaluated on the measured (ground) velocity.
  const Vec6 tau = model_.MassMatrix() * acceleration -
                   model_.Forces(s.nu, s.euler, Vec3::Zero(), ActuatorValues{});
  return tau.cwiseMax(tau_min_).cwiseMin(tau_max_);
}

}  // namespace auvsim
