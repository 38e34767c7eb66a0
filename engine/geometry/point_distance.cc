#include "engine/geometry/point_distance.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace auvsim {
namespace {

// Root of G(s) = sum_i (n_i / (s + r_i))^2 - 1 on [lo, hi] with G(lo) >= 0 >= G(hi). G is convex
// and decreasing there, so Newton steps from the left never overshoot; the bracket only guards
// against rounding.
template <int N>
double ConvexRoot(const std::array<double, N>& n, const std::array<double, N>& r, double lo,
                  double hi) {
  double s = lo;
  for (int iter = 0; iter < 200; ++iter) {
    double g = -1.0, dg = 0.0;
    for (int i = 0; i < N; ++i) {
      const double q = n[i] / (s + r[i]);
      g += q * q;
      dg -= 2.0 * q * q / (s + r[i]);
    }
    if (g > 0.0) {
      lo = s;
    } else if (g < 0.0) {
      hi = s;
    } else {
      return s;
    }
    double next = (dg < 0.0) ? s - g / dg : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - s) <= 1e-15 * std::max(1.0, std::abs(s))) return next;
    s = next;
  }
  return s;
}

// First quadrant, e0 >= e1 > 0, y0, y1 >= 0. Returns the distance and the nearest point.
double Ellipse2Sorted(double e0, double e1, double y0, double y1, double* x0, double* x1) {
  if (y1 > 0.0) {
    if (y0 > 0.0) {
      const double z0 = y0 / e0, z1 = y1 / e1;
      const double g = z0 * z0 + z1 * z1 - 1.0;
      if (g != 0.0) {
        const double r0 = (e0 / e1) * (e0 / e1);
        const std::array<double, 2> n{r0 * z0, z1};
        const std::array<double, 2> r{r0, 1.0};
        const double hi = g < 0.0 ? 0.0 : std::hypot(n[0], n[1]) - 1.0;
        const double s = ConvexRoot<2>(n, r, z1 - 1.0, hi);
        *x0 = r0 * y0 / (s + r0);
        *x1 = y1 / (s + 1.0);
      } else {
        *x0 = y0;
        *x1 = y1;
      }
    } else {
      *x0 = 0.0;
      *x1 = e1;
    }
  } else {
    const double numer0 = e0 * y0, denom0 = e0 * e0 - e1 * e1;
    if (numer0 < denom0) {
      const double xde0 = numer0 / denom0;
      *x0 = e0 * xde0;
      *x1 = e1 * std::sqrt(std::max(0.0, 1.0 - xde0 * xde0));
    } else {
      *x0 = e0;
      *x1 = 0.0;
    }
  }
  return std::hypot(*x0 - y0, *x1 - y1);
}

// First octant, e0 >= e1 >= e2 > 0, y >= 0.
double Ellipsoid3Sorted(const std::array<double, 3>& e, const std::array<double, 3>& y,
                        std::array<double, 3>* x) {
  if (y[2] > 0.0) {
    if (y[1] > 0.0) {
      if (y[0] > 0.0) {
        const double z0 = y[0] / e[0], z1 = y[1] / e[1], z2 = y[2] / e[2];
        const double g = z0 * z0 + z1 * z1 + z2 * z2 - 1.0;
        if (g != 0.0) {
          const double r0 = (e[0] / e[2]) * (e[0] / e[2]), r1 = (e[1] / e[2]) * (e[1] / e[2]);
          const std::array<double, 3> n{r0 * z0, r1 * z1, z2};
          const std::array<double, 3> r{r0, r1, 1.0};
          const double hi =
              g < 0.0 ? 0.0 : std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) - 1.0;
          const double s = ConvexRoot<3>(n, r, z2 - 1.0, hi);
          (*x)[0] = r0 * y[0] / (s + r0);
          (*x)[1] = r1 * y[1] / (s + r1);
          (*x)[2] = y[2] / (s + 1.0);
        } else {
          *x = y;
        }
      } else {
        (*x)[0] = 0.0;
        Ellipse2Sorted(e[1], e[2], y[1], y[2], &(*x)[1], &(*x)[2]);
      }
    } else {
      (*x)[1] = 0.0;
      if (y[0] > 0.0) {
        Ellipse2Sorted(e[0], e[2], y[0], y[2], &(*x)[0], &(*x)[2]);
      } else {
        (*x)[0] = 0.0;
        (*x)[2] = e[2];
      }
    }
  } else {
    const double denom0 = e[0] * e[0] - e[2] * e[2], denom1 = e[1] * e[1] - e[2] * e[2];
    const double numer0 = e[0] * y[0], numer1 = e[1] * y[1];
    bool computed = false;
    if (numer0 < denom0 && numer1 < denom1) {
      const double xde0 = numer0 / denom0, xde1 = numer1 / denom1;
      const double discr = 1.0 - xde0 * xde0 - xde1 * xde1;
      if (discr > 0.0) {
        (*x)[0] = e[0] * xde0;
        (*x)[1] = e[1] * xde1;
        (*x)[2] = e[2] * std::sqrt(discr);
        computed = true;
      }
    }
    if (!computed) {
      (*x)[2] = 0.0;
      Ellipse2Sorted(e[0], e[1], y[0], y[1], &(*x)[0], &(*x)[1]);
    }
  }
  const double d0 = (*x)[0] - y[0], d1 = (*x)[1] - y[1], d2 = (*x)[2] - y[2];
  return std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

}  // namespace

PointDistance EllipsoidPointDistance(const Vec3& radii, const Vec3& p) {
  // Sort axes by decreasing semi-axis and reflect into the first octant.
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return radii[a] > radii[b]; });
  std::array<double, 3> e, y, x;
  for (int i = 0; i < 3; ++i) {
    e[i] = radii[order[i]];
    y[i] = std::abs(p[order[i]]);
  }
  const double distance = Ellipsoid3Sorted(e, y, &x);
  PointDistance out;
  for (int i = 0; i < 3; ++i) out.nearest[order[i]] = std::copysign(x[i], p[order[i]]);
  const double level = (p.array() / radii.array()).square().sum();
  out.signed_distance = level < 1.0 ? -distance : distance;
  return out;
}

PointDistance2 EllipsePointDistance(const Eigen::Vector2d& radii, const Eigen::Vector2d& p) {
  const bool swap = radii[1] > radii[0];
  const int a = swap ? 1 : 0, b = swap ? 0 : 1;
  double x0 = 0.0, x1 = 0.0;
  const double distance =
      Ellipse2Sorted(radii[a], radii[b], std::abs(p[a]), std::abs(p[b]), &x0, &x1);
  PointDistance2 out;
  out.nearest[a] = std::copysign(x0, p[a]);
  out.nearest[b] = std::copysign(x1, p[b]);
  const double level = (p.array() / radii.array()).square().sum();
  out.signed_distance = level < 1.0 ? -distance : distance;
  return out;
}

PointDistance EllipticCylinderPointDistance(const Eigen::Vector2d& radii, double half_height,
                                            const Vec3& p) {
  // The solid is the intersection of an elliptic prism and a slab, so (exactly) its signed
  // distance combines the 2-D ellipse distance d2 and the slab distance dz.
  const PointDistance2 side = EllipsePointDistance(radii, p.head<2>());
  const double d2 = side.signed_distance;
  const double dz = std::abs(p.z()) - half_height;
  const double cap_z = std::copysign(half_height, p.z());
  PointDistance out;
  if (d2 > 0.0 && dz > 0.0) {
    out.signed_distance = std::hypot(d2, dz);
    out.nearest << side.nearest, cap_z;
  } else if (d2 > 0.0 || (d2 <= 0.0 && dz <= 0.0 && d2 >= dz)) {
    out.signed_distance = d2;
    out.nearest << side.nearest, p.z();
  } else {
    out.signed_distance = dz;
    out.nearest << p.x(), p.y(), cap_z;
  }
  return out;
}

}  // namespace auvsim
