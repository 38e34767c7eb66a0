#pragma once
// Sound inflation of obstacle constraints for the real hull.
//
// The hull capsule (a segment of half-length (L - d)/2 along body x, centred center_offset ahead
// of the CB, swept by radius d/2) is covered by n balls centred on that segment; each ball has
// radius (L - d)/(2n) + d/2, so every hull point is inside some ball. Each ball centre must then
// stay outside the obstacle grown by the ball radius plus the safety margin.
//
// Growing an axis-aligned ellipsoid E(Q), Q = diag(a^2), by a ball B_r is done with the
// Minkowski over-approximation E(Q) + B_r ⊂ E((1 + 1/p) Q + (1 + p) r^2 I) for any p > 0
// (axis-wise a + r is NOT conservative on the diagonals). p is chosen to minimize the volume.

#include <vector>

#include <Eigen/Core>

#include "engine/spec/world_spec.h"

namespace auvsim {

struct HullCover {
  std::vector<double> offsets;  // ball centres along body x, from the CB (m)
  double radius = 0.0;          // each ball's radius (m)
};

// Throws std::invalid_argument for balls < 1.
HullCover CoverCapsule(const HullSpec& hull, int balls);

// Semi-axes (2 or 3 components) of an axis-aligned ellipsoid containing E(diag(radii^2)) + B_r.
Eigen::VectorXd InflateEllipsoid(const Eigen::VectorXd& radii, double r);

// The support function of E(diag(radii^2)) in direction n: max over the ellipsoid of n . x.
double EllipsoidSupport(const Eigen::VectorXd& radii, const Eigen::VectorXd& n);

}  // namespace auvsim
