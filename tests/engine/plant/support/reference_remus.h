#pragma once
// An independent RK4 integration of Prestero's REMUS 100 equations for cross-checking the plant.
// Written in Fossen's matrix form from the coefficient table, sharing no force code with
// engine/plant: Euler-angle kinematics instead of Bullet's quaternion integration, a 6x6 LU solve
// instead of the precomputed inverse, and its own density scaling.

#include <functional>

#include "engine/common/types.h"
#include "engine/spec/remus100_coefficients.h"

namespace auvsim::testing {

struct ReferenceInputs {
  double thrust = 0.0;  // N
  double rudder = 0.0;  // rad
  double stern = 0.0;   // rad
  Vec6 tau = Vec6::Zero();
};

class ReferenceRemus {
 public:
  // `current_ned` is a constant water velocity in the NED frame.
  ReferenceRemus(const Remus100Coefficients& coefficients, double water_density,
                 bool propeller_torque, const Vec3& current_ned = Vec3::Zero());

  // d/dt of x = [nu, position, euler] (types.h order).
  Vec12 Derivative(const Vec12& x, const ReferenceInputs& inputs) const;
  // One classical RK4 step with the inputs held over the step.
  Vec12 Rk4Step(const Vec12& x, const ReferenceInputs& inputs, double h) const;
  // Integrates from t = 0 to `duration` with steps of h (duration must be a multiple of h);
  // `inputs_at(t)` is sampled at the start of each step, `record(t, x)` is called after each.
  Vec12 Simulate(const Vec12& x0, double duration, double h,
                 const std::function<ReferenceInputs(double)>& inputs_at,
                 const std::function<void(double, const Vec12&)>& record = {}) const;

  const Mat6& mass_matrix() const { return mass_; }

 private:
  Remus100Coefficients k_;  // density-scaled copy
  double rho_ratio_;
  bool propeller_torque_;
  Vec3 current_ned_;
  double m_;
  Vec3 r_g_;
  Mat3 inertia_;
  Mat6 added_mass_;
  Mat6 mass_;
  Mat6 mass_lu_inverse_;
};

}  // namespace auvsim::testing
