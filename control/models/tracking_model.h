#pragma once
// The paper's tracking prediction model (eq. 20-29): body accelerations u' are the inputs,
// x = [nu, eta] = [u v w p q r x y z phi theta psi], discretized with the paper's explicit Euler
// step x(k+1) = [v + T u'; eta + T J(eta) v].

#include <array>
#include <cmath>

namespace auvsim {

class TrackingModel {
 public:
  static constexpr int kNx = 12;
  static constexpr int kNu = 6;
  // Variables of [x; u] that enter the step nonlinearly (velocities and attitude): the Hessian
  // is taken over these only. Positions and u' enter linearly.
  static constexpr std::array<int, 9> kActive = {0, 1, 2, 3, 4, 5, 9, 10, 11};
  // Pose indices in x: position x, y, z, pitch, yaw (-1 = not a state).
  static constexpr std::array<int, 5> kPose = {6, 7, 8, 10, 11};

  explicit TrackingModel(double period) : period_(period) {}
  double period() const { return period_; }

  template <class S>
  void Step(const S* x, const S* u, S* xn) const {
    using std::cos;
    using std::sin;
    const double h = period_;
    const S& uu = x[0];
    const S& vv = x[1];
    const S& ww = x[2];
    const S& p = x[3];
    const S& q = x[4];
    const S& r = x[5];
    const S cf = cos(x[9]), sf = sin(x[9]);
    const S ct = cos(x[10]), st = sin(x[10]);
    const S cp = cos(x[11]), sp = sin(x[11]);
    for (int i = 0; i < 6; ++i) xn[i] = x[i] + h * u[i];
    xn[6] =
        x[6] + h * (cp * ct * uu + (cp * st * sf - sp * cf) * vv + (sp * sf + cp * cf * st) * ww);
    xn[7] =
        x[7] + h * (sp * ct * uu + (cp * cf + sf * st * sp) * vv + (sp * st * cf - cp * sf) * ww);
    xn[8] = x[8] + h * (-st * uu + ct * sf * vv + ct * cf * ww);
    const S tt = st / ct;
    xn[9] = x[9] + h * (p + sf * tt * q + cf * tt * r);
    xn[10] = x[10] + h * (cf * q - sf * r);
    xn[11] = x[11] + h * ((sf * q + cf * r) / ct);
  }

 private:
  double period_;
};

}  // namespace auvsim
