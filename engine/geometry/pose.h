#pragma once
// Rigid poses from the world file's conventions: zyx Euler angles (phi, theta, psi) about body
// x, y, z, so R = Rz(psi) Ry(theta) Rx(phi) maps body (or mesh) coordinates to NED.

#include <Eigen/Geometry>

#include "engine/common/types.h"

namespace auvsim {

inline Mat3 RotationFromEuler(const Vec3& euler) {
  return (Eigen::AngleAxisd(euler.z(), Vec3::UnitZ()) *
          Eigen::AngleAxisd(euler.y(), Vec3::UnitY()) * Eigen::AngleAxisd(euler.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

}  // namespace auvsim
