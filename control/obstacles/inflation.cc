#include "control/obstacles/inflation.h"

#include <cmath>
#include <stdexcept>

namespace auvsim {
namespace {

// Semi-axes for the Minkowski bound at parameter p.
Eigen::VectorXd Grown(const Eigen::VectorXd& radii, double r, double p) {
  return ((1.0 + 1.0 / p) * radii.array().square() + (1.0 + p) * r * r).sqrt().matrix();
}

double LogVolume(const Eigen::VectorXd& radii) { return radii.array().log().sum(); }

}  // namespace

HullCover CoverCapsule(const HullSpec& hull, int balls) {
  if (balls < 1) throw std::invalid_argument("hull cover needs at least one ball");
  const double half_segment = std::max(0.0, 0.5 * (hull.length - hull.diameter));
  HullCover cover;
  const double piece = half_segment / balls;  // half-length of the segment piece per ball
  for (int i = 0; i < balls; ++i) {
    cover.offsets.push_back(hull.center_offset - half_segment + piece * (2 * i + 1));
  }
  cover.radius = piece + 0.5 * hull.diameter;
  return cover;
}

Eigen::VectorXd InflateEllipsoid(const Eigen::VectorXd& radii, double r) {
  if (r <= 0.0) return radii;
  // Golden-section search of the (unimodal in log p) volume over p in [1e-4, 1e4].
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = std::log(1e-4), hi = std::log(1e4);
  double a = hi - phi * (hi - lo), b = lo + phi * (hi - lo);
  double fa = LogVolume(Grown(radii, r, std::exp(a)));
  double fb = LogVolume(Grown(radii, r, std::exp(b)));
  for (int it = 0; it < 60; ++it) {
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - phi * (hi - lo);
      fa = LogVolume(Grown(radii, r, std::exp(a)));
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + phi * (hi - lo);
      fb = LogVolume(Grown(radii, r, std::exp(b)));
    }
  }
  return Grown(radii, r, std::exp(0.5 * (lo + hi)));
}

double EllipsoidSupport(const Eigen::VectorXd& radii, const Eigen::VectorXd& n) {
  return std::sqrt((radii.array().square() * n.array().square()).sum());
}

}  // namespace auvsim
