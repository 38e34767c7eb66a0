#pragma once
// The simulated vehicle: one Bullet rigid body (double precision) whose hydrodynamic and
// actuator forces are applied from Bullet's internal pre-tick callback at every fixed substep.
// Owns the actuators (limits, rate limits) and the ocean current process.

#include <functional>
#include <memory>

#include <Eigen/Core>

#include "engine/common/types.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

class Plant {
 public:
  Plant(const VehicleSpec& vehicle, const EnvironmentSpec& environment, const PhysicsSpec& physics,
        unsigned seed);
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  // Actuator targets, one per input ([thrust, rudder, stern] or tau); clamped to their limits.
  // Rate limits are applied substep by substep.
  void SetCommand(const Eigen::VectorXd& command);
  // Advances `substeps` fixed substeps of 1 / physics.rate s, calling `after_each` after each.
  void Advance(int substeps, const std::function<void()>& after_each = {});

  double time() const;
  double substep() const;
  VehicleState State() const;
  Eigen::VectorXd Actuators() const;  // applied values after limits and rates
  Vec3 Current() const;               // water velocity now, NED

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace auvsim
