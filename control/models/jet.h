#pragma once
// Forward-mode differentiation scalars for the prediction models and obstacle constraints:
// Jet1<N> carries the gradient, Jet2<N> the gradient and the (symmetric) Hessian with respect to
// N seeded variables. Fixed sizes, no allocation: the NLP evaluates them per stage per iteration.
// Only the operations the models use are provided.

#include <cmath>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

namespace auvsim {

template <int N>
struct Jet1 {
  double v = 0.0;
  Eigen::Matrix<double, N, 1> g = Eigen::Matrix<double, N, 1>::Zero();

  Jet1() = default;
  Jet1(double value) : v(value) {}  // NOLINT: constants mix freely with jets
  // A result the arithmetic below overwrites entirely (see Jet2's).
  struct Uninitialized {};
  explicit Jet1(Uninitialized) : g() {}
  static Jet1 Variable(double value, int index) {
    Jet1 j(value);
    j.g[index] = 1.0;
    return j;
  }
};

template <int N>
struct Jet2 {
  // The Hessian is symmetric: its lower triangle, packed column by column, is what the jet
  // carries (N (N + 1) / 2 instead of N^2 entries: the 3-D model's 10 variables take 55 of
  // 100, and the arithmetic is per entry). Each packed entry is computed exactly as the lower
  // entry of the full matrix product would be, so results equal those of a full-matrix jet's
  // lower triangle bit for bit (jet_test).
  static constexpr int kPacked = N * (N + 1) / 2;
  using Vec = Eigen::Matrix<double, N, 1>;
  using Packed = Eigen::Matrix<double, kPacked, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  double v = 0.0;
  Vec g = Vec::Zero();
  Packed h = Packed::Zero();

  Jet2() = default;
  Jet2(double value) : v(value) {}  // NOLINT: constants mix freely with jets
  // A result the arithmetic below overwrites entirely: zeroing it first was a memset per
  // operation (3 % of an sqp_rti 3-D period, 0.05 ms of its 0.55).
  struct Uninitialized {};
  explicit Jet2(Uninitialized) : g(), h() {}
  static Jet2 Variable(double value, int index) {
    Jet2 j(value);
    j.g[index] = 1.0;
    return j;
  }
  // Where the Hessian's entry (r, c), r >= c, sits in h.
  static constexpr int PackedIndex(int r, int c) { return c * (2 * N - c - 1) / 2 + r; }
  // The Hessian's entry (r, c), either triangle.
  double H(int r, int c) const { return r >= c ? h[PackedIndex(r, c)] : h[PackedIndex(c, r)]; }
  // The full symmetric Hessian.
  Mat Hessian() const { return Unpacked(h); }
  // Packs the lower triangle of `m` (its upper triangle is not read).
  static Packed PackedLower(const Mat& m) {
    Packed p;
    for (int c = 0, i = 0; c < N; ++c) {
      for (int r = c; r < N; ++r) p[i++] = m(r, c);
    }
    return p;
  }
  // The symmetric matrix whose lower triangle `p` packs.
  static Mat Unpacked(const Packed& p) {
    Mat m;
    for (int c = 0, i = 0; c < N; ++c) {
      for (int r = c; r < N; ++r) m(r, c) = m(c, r) = p[i++];
    }
    return m;
  }
};

inline double ValueOf(double x) { return x; }
template <int N>
double ValueOf(const Jet1<N>& x) {
  return x.v;
}
template <int N>
double ValueOf(const Jet2<N>& x) {
  return x.v;
}

// ---- Jet1 arithmetic
template <int N>
Jet1<N> operator+(const Jet1<N>& a, const Jet1<N>& b) {
  Jet1<N> r{typename Jet1<N>::Uninitialized{}};
  r.v = a.v + b.v;
  r.g = a.g + b.g;
  return r;
}
template <int N>
Jet1<N> operator-(const Jet1<N>& a, const Jet1<N>& b) {
  Jet1<N> r{typename Jet1<N>::Uninitialized{}};
  r.v = a.v - b.v;
  r.g = a.g - b.g;
  return r;
}
template <int N>
Jet1<N> operator-(const Jet1<N>& a) {
  Jet1<N> r{typename Jet1<N>::Uninitialized{}};
  r.v = -a.v;
  r.g = -a.g;
  return r;
}
template <int N>
Jet1<N> operator*(const Jet1<N>& a, const Jet1<N>& b) {
  Jet1<N> r{typename Jet1<N>::Uninitialized{}};
  r.v = a.v * b.v;
  r.g = a.g * b.v + b.g * a.v;
  return r;
}
template <int N>
Jet1<N> operator/(const Jet1<N>& a, const Jet1<N>& b) {
  Jet1<N> r{typename Jet1<N>::Uninitialized{}};
  r.v = a.v / b.v;
  r.g = (a.g - b.g * r.v) / b.v;
  return r;
}
template <int N>
Jet1<N> operator+(const Jet1<N>& a, double b) {
  Jet1<N> r = a;
  r.v += b;
  return r;
}
template <int N>
Jet1<N> operator+(double b, const Jet1<N>& a) {
  return a + b;
}
template <int N>
Jet1<N> operator-(const Jet1<N>& a, double b) {
  return a + (-b);
}
template <int N>
Jet1<N> operator-(double b, const Jet1<N>& a) {
  return -a + b;
}
template <int N>
Jet1<N> operator*(const Jet1<N>& a, double b) {
  Jet1<N> r{typename Jet1<N>::Uninitialized{}};
  r.v = a.v * b;
  r.g = a.g * b;
  return r;
}
template <int N>
Jet1<N> operator*(double b, const Jet1<N>& a) {
  return a * b;
}
template <int N>
Jet1<N> operator/(const Jet1<N>& a, double b) {
  return a * (1.0 / b);
}
template <int N>
Jet1<N> sin(const Jet1<N>& a) {
  Jet1<N> r{typename Jet1<N>::Uninitialized{}};
  r.v = std::sin(a.v);
  r.g = a.g * std::cos(a.v);
  return r;
}
template <int N>
Jet1<N> cos(const Jet1<N>& a) {
  Jet1<N> r{typename Jet1<N>::Uninitialized{}};
  r.v = std::cos(a.v);
  r.g = a.g * -std::sin(a.v);
  return r;
}

// ---- Jet2 arithmetic
// f(std::integral_constant<int, c>) for c = 0 .. N-1: the packed Hessian's columns as fixed-size
// segments (lengths N - c), so that each column's update is one unrolled, vectorised expression.
template <int N, class F>
void ForEachColumn(F&& f) {
  [&]<int... C>(std::integer_sequence<int, C...>) { (f(std::integral_constant<int, C>{}), ...); }
  (std::make_integer_sequence<int, N>{});
}
template <int N>
Jet2<N> operator+(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> r{typename Jet2<N>::Uninitialized{}};
  r.v = a.v + b.v;
  r.g = a.g + b.g;
  r.h = a.h + b.h;
  return r;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> r{typename Jet2<N>::Uninitialized{}};
  r.v = a.v - b.v;
  r.g = a.g - b.g;
  r.h = a.h - b.h;
  return r;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a) {
  Jet2<N> r{typename Jet2<N>::Uninitialized{}};
  r.v = -a.v;
  r.g = -a.g;
  r.h = -a.h;
  return r;
}
template <int N>
Jet2<N> operator*(const Jet2<N>& a, const Jet2<N>& b) {
  Jet2<N> r{typename Jet2<N>::Uninitialized{}};
  r.v = a.v * b.v;
  r.g = a.g * b.v + b.g * a.v;
  // The full product's order: a.h b.v + b.h a.v, then + a.g b.g', then + b.g a.g'.
  r.h = a.h * b.v + b.h * a.v;
  ForEachColumn<N>([&](auto column) {
    constexpr int c = decltype(column)::value;
    auto h = r.h.template segment<N - c>(Jet2<N>::PackedIndex(c, c));
    h += a.g.template tail<N - c>() * b.g[c];
    h += b.g.template tail<N - c>() * a.g[c];
  });
  return r;
}
// Unary function with value f, first derivative d1, second derivative d2 at a.v.
template <int N>
Jet2<N> Chain(const Jet2<N>& a, double f, double d1, double d2) {
  Jet2<N> r{typename Jet2<N>::Uninitialized{}};
  r.v = f;
  r.g = a.g * d1;
  ForEachColumn<N>([&](auto column) {
    constexpr int c = decltype(column)::value;
    constexpr int i = Jet2<N>::PackedIndex(c, c);
    r.h.template segment<N - c>(i) =
        a.h.template segment<N - c>(i) * d1 + (a.g.template tail<N - c>() * a.g[c]) * d2;
  });
  return r;
}
template <int N>
Jet2<N> operator/(const Jet2<N>& a, const Jet2<N>& b) {
  const double inv = 1.0 / b.v;
  return a * Chain(b, inv, -inv * inv, 2.0 * inv * inv * inv);
}
template <int N>
Jet2<N> operator+(const Jet2<N>& a, double b) {
  Jet2<N> r = a;
  r.v += b;
  return r;
}
template <int N>
Jet2<N> operator+(double b, const Jet2<N>& a) {
  return a + b;
}
template <int N>
Jet2<N> operator-(const Jet2<N>& a, double b) {
  return a + (-b);
}
template <int N>
Jet2<N> operator-(double b, const Jet2<N>& a) {
  return -a + b;
}
template <int N>
Jet2<N> operator*(const Jet2<N>& a, double b) {
  Jet2<N> r{typename Jet2<N>::Uninitialized{}};
  r.v = a.v * b;
  r.g = a.g * b;
  r.h = a.h * b;
  return r;
}
template <int N>
Jet2<N> operator*(double b, const Jet2<N>& a) {
  return a * b;
}
template <int N>
Jet2<N> operator/(const Jet2<N>& a, double b) {
  return a * (1.0 / b);
}
template <int N>
Jet2<N> sin(const Jet2<N>& a) {
  const double s = std::sin(a.v);
  return Chain(a, s, std::cos(a.v), -s);
}
template <int N>
Jet2<N> cos(const Jet2<N>& a) {
  const double c = std::cos(a.v);
  return Chain(a, c, -std::sin(a.v), -c);
}

// x|x|: smooth enough for Newton (C1, piecewise-constant second derivative).
template <class T>
T SignedSquare(const T& x) {
  return ValueOf(x) >= 0.0 ? x * x : -(x * x);
}

}  // namespace auvsim
