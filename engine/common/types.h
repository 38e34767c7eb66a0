#pragma once
// Shared numeric types and the vehicle state layout used by every room.

#include <Eigen/Core>

namespace auvsim {

using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// Full vehicle state: NED position of the body origin (the centre of buoyancy), zyx Euler
// angles (phi, theta, psi), and body-frame velocities nu = [u v w p q r].
struct VehicleState {
  Vec3 position = Vec3::Zero();
  Vec3 euler = Vec3::Zero();
  Vec6 nu = Vec6::Zero();
};

// Index of each component in the 12-vector [nu, eta] = [u v w p q r x y z phi theta psi]
// (the paper's state order for the 6-DOF model).
enum StateIndex : int { kU = 0, kV, kW, kP, kQ, kR, kX, kY, kZ, kPhi, kTheta, kPsi };
using Vec12 = Eigen::Matrix<double, 12, 1>;

inline Vec12 ToVec12(const VehicleState& s) {
  Vec12 x;
  x << s.nu, s.position, s.euler;
  return x;
}
inline VehicleState FromVec12(const Vec12& x) {
  VehicleState s;
  s.nu = x.head<6>();
  s.position = x.segment<3>(6);
  s.euler = x.tail<3>();
  return s;
}

}  // namespace auvsim
