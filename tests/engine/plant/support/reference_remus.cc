#include "tests/engine/plant/support/reference_remus.h"

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace auvsim::testing {
namespace {

Mat3 Skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

// Body-to-NED rotation for zyx Euler angles, composed from elementary rotations.
Mat3 Rotation(const Vec3& euler) {
  const Eigen::AngleAxisd roll(euler[0], Vec3::UnitX());
  const Eigen::AngleAxisd pitch(euler[1], Vec3::UnitY());
  const Eigen::AngleAxisd yaw(euler[2], Vec3::UnitZ());
  return (yaw * pitch * roll).toRotationMatrix();
}

// Euler-angle rates from body angular velocity (Fossen T(Theta)).
Mat3 EulerRateMatrix(const Vec3& euler) {
  const double sf = std::sin(euler[0]), cf = std::cos(euler[0]);
  const double ct = std::cos(euler[1]), tt = std::tan(euler[1]);
  Mat3 t;
  t << 1, sf * tt, cf * tt, 0, cf, -sf, 0, sf / ct, cf / ct;
  return t;
}

}  // namespace

ReferenceRemus::ReferenceRemus(const Remus100Coefficients& coefficients, double water_density,
                               bool propeller_torque, const Vec3& current_ned)
    : k_(coefficients),
      rho_ratio_(water_density / 1030.0),
      propeller_torque_(propeller_torque),
      current_ned_(current_ned) {
  m_ = k_.W / k_.g;
  r_g_ = Vec3(0.0, 0.0, k_.zg);
  inertia_ = Vec3(k_.Ixx, k_.Iyy, k_.Izz).asDiagonal();

  // M_RB = [m I, -m S(r_g); m S(r_g), I_b] (Fossen 2011, eq. 3.44).
  Mat6 rigid;
  rigid << m_ * Mat3::Identity(), -m_ * Skew(r_g_), m_ * Skew(r_g_), inertia_;

  // M_A = -[derivatives], rows (X Y Z K M N), columns (u v w p q r).
  const Remus100Coefficients& k = k_;
  Mat6 derivatives;
  derivatives << k.Xud, 0, 0, 0, 0, 0,  //
      0, k.Yvd, 0, 0, 0, k.Yrd,         //
      0, 0, k.Zwd, 0, k.Zqd, 0,         //
      0, 0, 0, k.Kpd, 0, 0,             //
      0, 0, k.Mwd, 0, k.Mqd, 0,         //
      0, k.Nvd, 0, 0, 0, k.Nrd;
  added_mass_ = -rho_ratio_ * derivatives;
  mass_ = rigid + added_mass_;
  mass_lu_inverse_ = Eigen::PartialPivLU<Mat6>(mass_).inverse();
}

Vec12 ReferenceRemus::Derivative(const Vec12& x, const ReferenceInputs& in) const {
  const Remus100Coefficients& k = k_;
  const Vec6 nu = x.head<6>();
  const Vec3 euler = x.tail<3>();
  const Vec3 v = nu.head<3>(), omega = nu.tail<3>();
  const Mat3 rot = Rotation(euler);

  // Relative velocity nu_r = nu - [v_c; 0] with the NED current expressed in body axes.
  const Vec3 current_body = rot.transpose() * current_ned_;
  Vec6 nu_r = nu;
  nu_r.head<3>() -= current_body;
  const double ur = nu_r[0], vr = nu_r[1], wr = nu_r[2];
  const double p = nu[3], q = nu[4], r = nu[5];

  // C_RB(nu) = [m S(w), -m S(w) S(r_g); m S(r_g) S(w), -S(I_b w)] (Fossen 2011, eq. 3.57/3.60)
  // gives Prestero's rigid-body terms m(vr - wq), -m zg pr, ..., -(Izz - Iyy) qr.
  Mat6 c_rb;
  c_rb << m_ * Skew(omega), -m_ * Skew(omega) * Skew(r_g_), m_ * Skew(r_g_) * Skew(omega),
      -Skew(inertia_ * omega);

  // C_A(nu_r): Prestero's added-mass cross terms as a velocity-dependent matrix, so that
  // -C_A nu_r = [Xwq wq + Xqq q^2 + Xvr vr + Xrr r^2; Ywp wp + Ypq pq; Zvp vp + Zrp rp; 0;
  //              Mvp vp + Mrp rp; Nwp wp + Npq pq].
  Mat6 c_a = Mat6::Zero();
  c_a.row(0) << 0, k.Xvr * r, k.Xwq * q, 0, k.Xqq * q, k.Xrr * r;
  c_a.row(1) << 0, 0, k.Ywp * p, k.Ypq * q, 0, 0;
  c_a.row(2) << 0, k.Zvp * p, 0, 0, 0, k.Zrp * p;
  c_a.row(4) << 0, k.Mvp * p, 0, 0, 0, k.Mrp * p;
  c_a.row(5) << 0, 0, k.Nwp * p, k.Npq * q, 0, 0;
  c_a *= -rho_ratio_;

  // D(nu_r): crossflow/axial/rolling drag (|.| terms) and body+fin lift (u-proportional terms,
  // Yuv, Yur, Zuw, Zuq, Muw, Muq, Nuv, Nur), -D nu_r being the force.
  Mat6 d = Mat6::Zero();
  d.row(0) << k.Xuu * std::abs(ur), 0, 0, 0, 0, 0;
  d.row(1) << 0, k.Yvv * std::abs(vr) + k.Yuv * ur, 0, 0, 0, k.Yrr * std::abs(r) + k.Yur * ur;
  d.row(2) << 0, 0, k.Zww * std::abs(wr) + k.Zuw * ur, 0, k.Zqq * std::abs(q) + k.Zuq * ur, 0;
  d.row(3) << 0, 0, 0, k.Kpp * std::abs(p), 0, 0;
  d.row(4) << 0, 0, k.Mww * std::abs(wr) + k.Muw * ur, 0, k.Mqq * std::abs(q) + k.Muq * ur, 0;
  d.row(5) << 0, k.Nvv * std::abs(vr) + k.Nuv * ur, 0, 0, 0, k.Nrr * std::abs(r) + k.Nur * ur;
  d *= -rho_ratio_;

  // g(eta) for r_g = (0, 0, zg), r_b = 0 (Fossen 2011, eq. 4.6).
  const double sf = std::sin(euler[0]), cf = std::cos(euler[0]);
  const double st = std::sin(euler[1]), ct = std::cos(euler[1]);
  const double weight = k.W, buoyancy = rho_ratio_ * k.B;
  const Vec3 r_b = Vec3::Zero();
  Vec6 g;
  g << (weight - buoyancy) * st, -(weight - buoyancy) * ct * sf, -(weight - buoyancy) * ct * cf,
      -(r_g_.y() * weight - r_b.y() * buoyancy) * ct * cf +
          (r_g_.z() * weight - r_b.z() * buoyancy) * ct * sf,
      (r_g_.z() * weight - r_b.z() * buoyancy) * st +
          (r_g_.x() * weight - r_b.x() * buoyancy) * ct * cf,
      -(r_g_.x() * weight - r_b.x() * buoyancy) * ct * sf -
          (r_g_.y() * weight - r_b.y() * buoyancy) * st;

  // Control forces tau = B(u_r) delta + propeller + generalized tau.
  Eigen::Matrix<double, 6, 2> fin = Eigen::Matrix<double, 6, 2>::Zero();
  fin(1, 0) = k.Yuudr;
  fin(5, 0) = k.Nuudr;
  fin(2, 1) = k.Zuuds;
  fin(4, 1) = k.Muuds;
  Vec6 tau = rho_ratio_ * ur * ur * fin * Eigen::Vector2d(in.rudder, in.stern);
  tau[0] += in.thrust;
  if (propeller_torque_) tau[3] += in.thrust * (k.Kprop / k.Xprop);
  tau += in.tau;

  // M_RB nu_dot + M_A nu_r_dot + C_RB nu + C_A nu_r + D nu_r + g = tau, with
  // nu_r_dot = nu_dot - [-omega x v_c; 0] for a current fixed in NED.
  Vec6 current_rate = Vec6::Zero();
  current_rate.head<3>() = -omega.cross(current_body);
  const Vec6 rhs = tau - c_rb * nu - c_a * nu_r - d * nu_r - g + added_mass_ * current_rate;

  Vec12 dx;
  dx.head<6>() = mass_lu_inverse_ * rhs;
  dx.segment<3>(6) = rot * v;
  dx.tail<3>() = EulerRateMatrix(euler) * omega;
  return dx;
}

Vec12 ReferenceRemus::Rk4Step(const Vec12& x, const ReferenceInputs& in, double h) const {
  const Vec12 k1 = Derivative(x, in);
  const Vec12 k2 = Derivative(x + 0.5 * h * k1, in);
  const Vec12 k3 = Derivative(x + 0.5 * h * k2, in);
  const Vec12 k4 = Derivative(x + h * k3, in);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

Vec12 ReferenceRemus::Simulate(const Vec12& x0, double duration, double h,
                               const std::function<ReferenceInputs(double)>& inputs_at,
                               const std::function<void(double, const Vec12&)>& record) const {
  const long steps = std::lround(duration / h);
  Vec12 x = x0;
  for (long i = 0; i < steps; ++i) {
    const double t = static_cast<double>(i) * h;
    x = Rk4Step(x, inputs_at(t), h);
    if (record) record(static_cast<double>(i + 1) * h, x);
  }
  return x;
}

}  // namespace auvsim::testing
