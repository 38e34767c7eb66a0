#pragma once
// The paper's underactuated horizontal-plane model (eq. 8-19, 38-42): x = [u v r x y psi],
// inputs [T_prop, delta_r]. Prestero's surge/sway/yaw equations with the world's coefficients;
// fin forces follow Prestero's u^2 law (Yuudr u^2 delta, Nuudr u^2 delta). The model matrices
// depend on the state, so they are re-evaluated at every stage of the prediction (eq. 40-41).
// Explicit Euler with substeps of at most 0.1 s.

#include <array>
#include <cmath>

#include "control/models/euler_steps.h"
#include "control/models/jet.h"
#include "engine/spec/remus100_coefficients.h"

namespace auvsim {

class HorizontalModel {
 public:
  static constexpr int kNx = 6;
  static constexpr int kNu = 2;
  static constexpr std::array<int, 6> kActive = {0, 1, 2, 5, 6, 7};  // u v r psi T delta
  static constexpr std::array<int, 5> kPose = {3, 4, -1, -1, 5};

  HorizontalModel(const Remus100Coefficients& c, double period);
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
    const S& r = x[2];
    const S uu = u * u;
    const S fu = c_.Xuu * SignedSquare(u) + (c_.Xvr + m_) * v * r + c_.Xrr * r * r + in[0];
    const S fv = c_.Yvv * SignedSquare(v) + c_.Yrr * SignedSquare(r) + (c_.Yur - m_) * u * r +
                 c_.Yuv * u * v + c_.Yuudr * uu * in[1];
    const S fr = c_.Nvv * SignedSquare(v) + c_.Nrr * SignedSquare(r) + c_.Nur * u * r +
                 c_.Nuv * u * v + c_.Nuudr * uu * in[1];
    d[0] = fu * inv_mu_;
    d[1] = inv_m2_[0] * fv + inv_m2_[1] * fr;
    d[2] = inv_m2_[2] * fv + inv_m2_[3] * fr;
    const S cp = cos(x[5]), sp = sin(x[5]);
    d[3] = cp * u - sp * v;
    d[4] = sp * u + cp * v;
    d[5] = r;
  }

 private:
  Remus100Coefficients c_;
  double period_;
  int substeps_;
  double m_;
  double inv_mu_;
  std::array<double, 4> inv_m2_;  // row-major inverse of [[m - Yvd, -Yrd], [-Nvd, Izz - Nrd]]
};

}  // namespace auvsim
