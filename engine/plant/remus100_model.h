#pragma once
// Prestero's 6-DOF REMUS 100 equations of motion (docs/references.md#remus100) in Fossen's form
//   M nu_dot = F(nu, eta, current, actuators)
// where F holds every non-inertial term: rigid-body Coriolis, hydrodynamic forces evaluated with
// the velocity relative to the water, hydrostatics, fin lift, propeller, and generalized tau.

#include "engine/common/types.h"
#include "engine/spec/remus100_coefficients.h"

namespace auvsim {

struct ActuatorValues {
  double thrust = 0.0;      // N
  double rudder = 0.0;      // rad, + trailing edge to port
  double stern = 0.0;       // rad, + trailing edge down
  Vec6 tau = Vec6::Zero();  // fully actuated generalized force at the CB
};

class Remus100Model {
 public:
  // Coefficients are Prestero's at rho = 1030 kg/m^3; hydrodynamic terms and B scale with
  // water_density / 1030.
  Remus100Model(const Remus100Coefficients& coefficients, double water_density,
                bool propeller_torque);

  const Remus100Coefficients& coefficients() const { return c_; }
  double mass() const { return m_; }
  const Mat6& MassMatrix() const { return M_; }
  const Mat6& InverseMassMatrix() const { return M_inv_; }

  // F: all generalized forces except the inertial M * nu_dot term. `current_body` is the water
  // velocity in body axes.
  Vec6 Forces(const Vec6& nu, const Vec3& euler, const Vec3& current_body,
              const ActuatorValues& actuators) const;
  // nu_dot = M^-1 (F - M_A [omega x v_c; 0]) for a current constant in the NED frame.
  Vec6 Accelerations(const Vec6& nu, const Vec3& euler, const Vec3& current_body,
                     const ActuatorValues& actuators) const;

 private:
  Remus100Coefficients c_;  // density-scaled
  bool propeller_torque_;
  double m_;
  Mat6 M_, M_inv_, M_added_;
};

}  // namespace auvsim
