#include "engine/plant/remus100_model.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace auvsim {
namespace {

constexpr double kReferenceDensity = 1030.0;  // density of Prestero's coefficients, kg/m^3

// Every hydrodynamic coefficient (drag, lift, added mass, cross terms, fins) and the buoyancy
// are proportional to the water density; weight, mass, inertia and the propeller are not.
Remus100Coefficients ScaleToDensity(Remus100Coefficients c, double water_density) {
  if (!(water_density > 0.0) || !std::isfinite(water_density)) {
    throw std::invalid_argument("Remus100Model: water_density must be positive and finite");
  }
  const double s = water_density / kReferenceDensity;
  for (double* k :
       {&c.B,   &c.Xuu, &c.Yvv, &c.Yrr, &c.Zww, &c.Zqq,   &c.Kpp,   &c.Mww,   &c.Mqq,
        &c.Nvv, &c.Nrr, &c.Xud, &c.Yvd, &c.Zwd, &c.Kpd,   &c.Mqd,   &c.Nrd,   &c.Yrd,
        &c.Zqd, &c.Mwd, &c.Nvd, &c.Xwq, &c.Xqq, &c.Xvr,   &c.Xrr,   &c.Yuv,   &c.Ywp,
        &c.Yur, &c.Ypq, &c.Zuw, &c.Zuq, &c.Zvp, &c.Zrp,   &c.Muw,   &c.Muq,   &c.Mvp,
        &c.Mrp, &c.Nuv, &c.Nwp, &c.Nur, &c.Npq, &c.Yuudr, &c.Nuudr, &c.Zuuds, &c.Muuds}) {
    *k *= s;
  }
  return c;
}

}  // namespace

Remus100Model::Remus100Model(const Remus100Coefficients& coefficients, double water_density,
                             bool propeller_torque)
    : c_(ScaleToDensity(coefficients, water_density)), propeller_torque_(propeller_torque) {
  if (!(c_.W > 0.0) || !(c_.g > 0.0) || !(c_.Ixx > 0.0) || !(c_.Iyy > 0.0) || !(c_.Izz > 0.0)) {
    throw std::invalid_argument("Remus100Model: W, g, Ixx, Iyy, Izz must be positive");
  }
  if (propeller_torque_ && c_.Xprop == 0.0) {
    throw std::invalid_argument("Remus100Model: Xprop must be nonzero when propeller_torque is on");
  }
  m_ = c_.W / c_.g;
  const double mzg = m_ * c_.zg;

  // Added mass (Prestero eq. 6.8 with xg = yg = 0, docs/references.md#remus-conventions): the
  // table's coefficients enter with a minus sign, including the sway-yaw and heave-pitch
  // couplings.
  M_added_.setZero();
  M_added_(0, 0) = -c_.Xud;
  M_added_(1, 1) = -c_.Yvd;
  M_added_(2, 2) = -c_.Zwd;
  M_added_(3, 3) = -c_.Kpd;
  M_added_(4, 4) = -c_.Mqd;
  M_added_(5, 5) = -c_.Nrd;
  M_added_(1, 5) = -c_.Yrd;
  M_added_(5, 1) = -c_.Nvd;
  M_added_(2, 4) = -c_.Zqd;
  M_added_(4, 2) = -c_.Mwd;

  Mat6 rigid = Mat6::Zero();
  rigid.diagonal() << m_, m_, m_, c_.Ixx, c_.Iyy, c_.Izz;
  rigid(0, 4) = rigid(4, 0) = mzg;
  rigid(1, 3) = rigid(3, 1) = -mzg;

  M_ = rigid + M_added_;
  Eigen::FullPivLU<Mat6> lu(M_);
  if (!lu.isInvertible()) {
    throw std::invalid_argument("Remus100Model: mass matrix (rigid body + added mass) is singular");
  }
  M_inv_ = lu.inverse();
}

Vec6 Remus100Model::Forces(const Vec6& nu, const Vec3& euler, const Vec3& current_body,
                           const ActuatorValues& actuators) const {
  const Remus100Coefficients& c = c_;
  const double u = nu[0], v = nu[1], w = nu[2], p = nu[3], q = nu[4], r = nu[5];
  // Hydrodynamic terms see the velocity relative to the water; rotation is unaffected.
  const double ur = u - current_body[0], vr = v - current_body[1], wr = w - current_body[2];

  const double sphi = std::sin(euler[0]), cphi = std::cos(euler[0]);
  const double sth = std::sin(euler[1]), cth = std::cos(euler[1]);
  const double m = m_, mzg = m_ * c.zg;
  const double w_minus_b = c.W - c.B;
  const double ur2 = ur * ur;
  const double dr = actuators.rudder, ds = actuators.stern;

  Vec6 f;
  // Rigid-body Coriolis/centripetal terms with r_g = (0, 0, zg), absolute velocities.
  f[0] = m * (v * r - w * q - c.zg * p * r);
  f[1] = m * (w * p - u * r - c.zg * q * r);
  f[2] = m * (u * q - v * p + c.zg * (p * p + q * q));
  f[3] = -(c.Izz - c.Iyy) * q * r - mzg * w * p + mzg * u * r;
  f[4] = -(c.Ixx - c.Izz) * r * p + mzg * v * r - mzg * w * q;
  f[5] = -(c.Iyy - c.Ixx) * p * q;

  // Prestero's hydrodynamic sums (drag, lift, added-mass cross terms, fins).
  f[0] +=
      c.Xuu * ur * std::abs(ur) + c.Xwq * wr * q + c.Xqq * q * q + c.Xvr * vr * r + c.Xrr * r * r;
  f[1] += c.Yvv * vr * std::abs(vr) + c.Yrr * r * std::abs(r) + c.Yuv * ur * vr + c.Ywp * wr * p +
          c.Yur * ur * r + c.Ypq * p * q + c.Yuudr * ur2 * dr;
  f[2] += c.Zww * wr * std::abs(wr) + c.Zqq * q * std::abs(q) + c.Zuw * ur * wr + c.Zuq * ur * q +
          c.Zvp * vr * p + c.Zrp * r * p + c.Zuuds * ur2 * ds;
  f[3] += c.Kpp * p * std::abs(p);
  f[4] += c.Mww * wr * std::abs(wr) + c.Mqq * q * std::abs(q) + c.Muw * ur * wr + c.Muq * ur * q +
          c.Mvp * vr * p + c.Mrp * r * p + c.Muuds * ur2 * ds;
  f[5] += c.Nvv * vr * std::abs(vr) + c.Nrr * r * std::abs(r) + c.Nuv * ur * vr + c.Nwp * wr * p +
          c.Nur * ur * r + c.Npq * p * q + c.Nuudr * ur2 * dr;

  // Hydrostatics with the origin at the CB (xb = yb = zb = 0) and xg = yg = 0.
  f[0] -= w_minus_b * sth;
  f[1] += w_minus_b * cth * sphi;
  f[2] += w_minus_b * cth * cphi;
  f[3] -= c.zg * c.W * cth * sphi;
  f[4] -= c.zg * c.W * sth;

  // Propeller: thrust along x, reaction torque proportional to thrust.
  f[0] += actuators.thrust;
  if (propeller_torque_) f[3] += c.Kprop * actuators.thrust / c.Xprop;

  f += actuators.tau;
  return f;
}

Vec6 Remus100Model::Accelerations(const Vec6& nu, const Vec3& euler, const Vec3& current_body,
                                  const ActuatorValues& actuators) const {
  Vec6 rhs = Forces(nu, euler, current_body, actuators);
  // A current constant in NED seen from rotating body axes changes as d(v_c)/dt = -omega x v_c;
  // the added mass reacts to the relative acceleration nu_dot - [d(v_c)/dt; 0].
  const Vec3 omega_cross_vc = nu.tail<3>().cross(current_body);
  rhs.noalias() -= M_added_.leftCols<3>() * omega_cross_vc;
  return M_inv_ * rhs;
}

}  // namespace auvsim
