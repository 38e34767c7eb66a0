#pragma once
// The paper's 3-D underactuated model (§4.4): the horizontal model extended with heave and pitch,
// x = [u v w q r x y z theta psi], inputs [T_prop, delta_r, delta_s]. Prestero's X, Y, Z, M, N
// equations with roll p = phi = 0, including the CG-CB coupling (m zg terms), the pitch restoring
// moment -zg W sin(theta) and the net weight (W - B). Explicit Euler, substeps of at most 0.1 s.

#include <array>
#include <cmath>

#include <Eigen/Core>

#include "control/models/euler_steps.h"
#include "control/models/jet.h"
#include "engine/spec/remus100_coefficients.h"

namespace auvsim {

class ThreeDModel {
 public:
  static constexpr int kNx = 10;
  static constexpr int kNu = 3;
  // u v w q r theta psi and the three inputs.
  static constexpr std::array<int, 10> kActive = {0, 1, 2, 3, 4, 8, 9, 10, 11, 12};
  static constexpr std::array<int, 5> kPose = {5, 6, 7, 8, 9};

  ThreeDModel(const Remus100Coefficients& c, double period);
  double period() const { return period_; }

  template <class S>
  void Step(const S* x, const S* in, S* xn) const {
    EulerSteps<kNx>(*this, period_, substeps_, x, in, xn);
  }

  template <class S>
  void Rates(const S* x, const S* in, S* d) const {
    using std::cos;
    using std::sin;
    const S& u = x[0];
    const S& v = x[1];
    const S& w = x[2];
    const S& q = x[3];
    const S& r = x[4];
    const S ct = cos(x[8]), st = sin(x[8]);
    const S cp = cos(x[9]), sp = sin(x[9]);
    const S uu = u * u;
    const double mzg = m_ * c_.zg;
    S f[5];
    f[0] = c_.Xuu * SignedSquare(u) + (c_.Xwq - m_) * w * q + c_.Xqq * q * q +
           (c_.Xvr + m_) * v * r + c_.Xrr * r * r + in[0] - (c_.W - c_.B) * st;
    f[1] = c_.Yvv * SignedSquare(v) + c_.Yrr * SignedSquare(r) + c_.Yuv * u * v +
           (c_.Yur - m_) * u * r - mzg * q * r + c_.Yuudr * uu * in[1];
    f[2] = c_.Zww * SignedSquare(w) + c_.Zqq * SignedSquare(q) + c_.Zuw * u * w +
           (c_.Zuq + m_) * u * q + mzg * q * q + c_.Zuuds * uu * in[2] + (c_.W - c_.B) * ct;
    f[3] = c_.Mww * SignedSquare(w) + c_.Mqq * SignedSquare(q) + c_.Muw * u * w + c_.Muq * u * q +
           mzg * v * r - mzg * w * q - c_.zg * c_.W * st + c_.Muuds * uu * in[2];
    f[4] = c_.Nvv * SignedSquare(v) + c_.Nrr * SignedSquare(r) + c_.Nuv * u * v + c_.Nur * u * r +
           c_.Nuudr * uu * in[1];
    for (int i = 0; i < 5; ++i) {
      S acc = inv_mass_(i, 0) * f[0];
      for (int j = 1; j < 5; ++j) acc = acc + inv_mass_(i, j) * f[j];
      d[i] = acc;
    }
    d[5] = cp * ct * u - sp * v + cp * st * w;
    d[6] = sp * ct * u + cp * v + sp * st * w;
    d[7] = -st * u + ct * w;
    d[8] = q;
    d[9] = r / ct;
  }

 private:
  Remus100Coefficients c_;
  double period_;
  int substeps_;
  double m_;
  Eigen::Matrix<double, 5, 5> inv_mass_;
};

}  // namespace auvsim
