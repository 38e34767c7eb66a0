// Jet2 keeps its Hessian's lower triangle packed: its arithmetic must equal, bit for bit, the
// lower triangle of a jet that carries the full matrix and computes it with Eigen's products
// (FullJet2 below, the representation before the packing), so that packing changed no result.

#include "control/models/jet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/models/active_jet_step.h"
#include "control/models/horizontal_model.h"
#include "control/models/model_coefficients.h"
#include "control/models/three_d_model.h"
#include "control/models/tracking_model.h"

namespace auvsim {
namespace {

// The full-matrix second-order jet: the same operations, as Eigen expressions.
template <int N>
struct FullJet2 {
  double v = 0.0;
  Eigen::Matrix<double, N, 1> g = Eigen::Matrix<double, N, 1>::Zero();
  Eigen::Matrix<double, N, N> h = Eigen::Matrix<double, N, N>::Zero();
  FullJet2() = default;
  FullJet2(double value) : v(value) {}  // NOLINT: constants mix freely with jets
  static FullJet2 Variable(double value, int index) {
    FullJet2 j(value);
    j.g[index] = 1.0;
    return j;
  }
};
template <int N>
double ValueOf(const FullJet2<N>& x) {
  return x.v;
}
template <int N>
FullJet2<N> operator+(const FullJet2<N>& a, const FullJet2<N>& b) {
  FullJet2<N> r;
  r.v = a.v + b.v;
  r.g = a.g + b.g;
  r.h = a.h + b.h;
  return r;
}
template <int N>
FullJet2<N> operator-(const FullJet2<N>& a) {
  FullJet2<N> r;
  r.v = -a.v;
  r.g = -a.g;
  r.h = -a.h;
  return r;
}
template <int N>
FullJet2<N> operator-(const FullJet2<N>& a, const FullJet2<N>& b) {
  FullJet2<N> r;
  r.v = a.v - b.v;
  r.g = a.g - b.g;
  r.h = a.h - b.h;
  return r;
}
template <int N>
FullJet2<N> operator*(const FullJet2<N>& a, const FullJet2<N>& b) {
  FullJet2<N> r;
  r.v = a.v * b.v;
  r.g = a.g * b.v + b.g * a.v;
  r.h = a.h * b.v + b.h * a.v + a.g * b.g.transpose() + b.g * a.g.transpose();
  return r;
}
template <int N>
FullJet2<N> Chain(const FullJet2<N>& a, double f, double d1, double d2) {
  FullJet2<N> r;
  r.v = f;
  r.g = a.g * d1;
  r.h = a.h * d1 + (a.g * a.g.transpose()) * d2;
  return r;
}
template <int N>
FullJet2<N> operator/(const FullJet2<N>& a, const FullJet2<N>& b) {
  const double inv = 1.0 / b.v;
  return a * Chain(b, inv, -inv * inv, 2.0 * inv * inv * inv);
}
template <int N>
FullJet2<N> operator+(const FullJet2<N>& a, double b) {
  FullJet2<N> r = a;
  r.v += b;
  return r;
}
template <int N>
FullJet2<N> operator+(double b, const FullJet2<N>& a) {
  return a + b;
}
template <int N>
FullJet2<N> operator-(const FullJet2<N>& a, double b) {
  return a + (-b);
}
template <int N>
FullJet2<N> operator-(double b, const FullJet2<N>& a) {
  return -a + b;
}
template <int N>
FullJet2<N> operator*(const FullJet2<N>& a, double b) {
  FullJet2<N> r;
  r.v = a.v * b;
  r.g = a.g * b;
  r.h = a.h * b;
  return r;
}
template <int N>
FullJet2<N> operator*(double b, const FullJet2<N>& a) {
  return a * b;
}
template <int N>
FullJet2<N> operator/(const FullJet2<N>& a, double b) {
  return a * (1.0 / b);
}
template <int N>
FullJet2<N> sin(const FullJet2<N>& a) {
  const double s = std::sin(a.v);
  return Chain(a, s, std::cos(a.v), -s);
}
template <int N>
FullJet2<N> cos(const FullJet2<N>& a) {
  const double c = std::cos(a.v);
  return Chain(a, c, -std::sin(a.v), -c);
}

template <int N>
void ExpectSameLowerTriangle(const Jet2<N>& packed, const FullJet2<N>& full) {
  EXPECT_EQ(packed.v, full.v);
  for (int i = 0; i < N; ++i) EXPECT_EQ(packed.g[i], full.g[i]) << "gradient " << i;
  for (int c = 0; c < N; ++c) {
    for (int r = c; r < N; ++r) {
      EXPECT_EQ(packed.H(r, c), full.h(r, c)) << "Hessian (" << r << ", " << c << ")";
      EXPECT_EQ(packed.H(c, r), full.h(r, c)) << "Hessian (" << c << ", " << r << ") mirrors";
    }
  }
}

// A chain of every operation on random operands, both representations side by side.
TEST(Jet2Test, PackedArithmeticEqualsTheFullMatrixLowerTriangleBitForBit) {
  constexpr int kN = 7;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> value(-2.0, 2.0);
  Jet2<kN> p[kN];
  FullJet2<kN> f[kN];
  for (int i = 0; i < kN; ++i) {
    const double x = value(rng);
    p[i] = Jet2<kN>::Variable(x, i);
    f[i] = FullJet2<kN>::Variable(x, i);
  }
  for (int round = 0; round < 40; ++round) {
    const int a = round % kN, b = (3 * round + 1) % kN, c = (5 * round + 2) % kN;
    const double s = value(rng);
    p[a] = sin(p[b]) * p[c] + cos(p[a]) * s - p[b] / (2.5 + p[c] * p[c]);
    f[a] = sin(f[b]) * f[c] + cos(f[a]) * s - f[b] / (2.5 + f[c] * f[c]);
    p[b] = SignedSquare(p[a] - p[c]) / 3.0 - (1.0 - p[b] * s);
    f[b] = SignedSquare(f[a] - f[c]) / 3.0 - (1.0 - f[b] * s);
    p[c] = -p[c] + p[a] * p[b] * 0.25;
    f[c] = -f[c] + f[a] * f[b] * 0.25;
  }
  for (int i = 0; i < kN; ++i) ExpectSameLowerTriangle(p[i], f[i]);
}

// One prediction step of each MPC model over its nonlinear variables, as the MPC's Lagrangian
// Hessian takes it.
template <class Model>
void ExpectSameStep(const Model& model, std::mt19937* rng) {
  constexpr int kNa = static_cast<int>(Model::kActive.size());
  std::uniform_real_distribution<double> value(-0.4, 0.4);
  double x[Model::kNx], u[Model::kNu];
  for (double& v : x) v = value(*rng);
  for (double& v : u) v = value(*rng);
  x[0] += 1.5;  // surge speed near cruise
  Jet2<kNa> packed[Model::kNx];
  StepOverActiveJets(model, x, u, packed);
  FullJet2<kNa> xs[Model::kNx], us[Model::kNu], full[Model::kNx];
  for (int i = 0; i < Model::kNx; ++i) xs[i] = FullJet2<kNa>(x[i]);
  for (int i = 0; i < Model::kNu; ++i) us[i] = FullJet2<kNa>(u[i]);
  for (int a = 0; a < kNa; ++a) {
    const int v = Model::kActive[a];
    if (v < Model::kNx) {
      xs[v] = FullJet2<kNa>::Variable(x[v], a);
    } else {
      us[v - Model::kNx] = FullJet2<kNa>::Variable(u[v - Model::kNx], a);
    }
  }
  model.Step(xs, us, full);
  for (int i = 0; i < Model::kNx; ++i) {
    SCOPED_TRACE("state " + std::to_string(i));
    ExpectSameLowerTriangle(packed[i], full[i]);
  }
}

TEST(Jet2Test, ModelStepsEqualTheFullMatrixJetsBitForBit) {
  const Remus100Coefficients coefficients;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    ExpectSameStep(HorizontalModel(coefficients, 0.1), &rng);
    ExpectSameStep(ThreeDModel(coefficients, 0.2), &rng);
    ExpectSameStep(TrackingModel(0.1), &rng);
  }
}

TEST(Jet2Test, PackingRoundTripsASymmetricMatrix) {
  Eigen::Matrix<double, 4, 4> m = Eigen::Matrix<double, 4, 4>::Random();
  m = (m + m.transpose()).eval();
  const Jet2<4>::Packed packed = Jet2<4>::PackedLower(m);
  EXPECT_EQ(Jet2<4>::Unpacked(packed), m);
  Jet2<4> j;
  j.h = packed;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) EXPECT_EQ(j.H(r, c), m(r, c));
  }
  EXPECT_EQ(Jet2<4>::PackedIndex(3, 3), Jet2<4>::kPacked - 1);
}

}  // namespace
}  // namespace auvsim
