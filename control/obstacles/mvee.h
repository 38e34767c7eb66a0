#pragma once
// Minimum-volume enclosing ellipsoid (MVEE) of a 3-D point set, and the convex hull it is
// computed on (only hull vertices matter).
//
// Khachiyan's algorithm with Todd-Yildirim away steps and a Kumar-Yildirim initial core set,
// computing only the diagonal M_i = q_i^T X^-1 q_i of the big N x N matrix (O(N d^2) per
// iteration). At termination the ellipsoid is rescaled by the largest M_i so that every input
// point satisfies (p - c)^T A (p - c) <= 1 exactly (up to rounding): enclosure is guaranteed by
// construction, and the volume is within (1 + tolerance)^(3/2) of the minimum.

#include <vector>

#include "engine/common/types.h"

namespace auvsim {

// An oriented ellipsoid {x : (x - c)^T A (x - c) <= 1}, A = R diag(1/radii^2) R^T.
struct EllipsoidPiece {
  Vec3 center = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();  // columns: the semi-axis directions
  Vec3 radii = Vec3::Ones();

  Mat3 Shape() const;  // A
  double Level(const Vec3& p) const { return (p - center).dot(Shape() * (p - center)); }
  double Volume() const;
};

struct ConvexHull {
  std::vector<Vec3> vertices;
  double volume = 0.0;
};

// Convex hull of `points` (Bullet's btConvexHullComputer). Volume 0 for planar input.
ConvexHull ComputeConvexHull(const std::vector<Vec3>& points);

struct MveeOptions {
  double tolerance = 1e-4;  // stop when max M_i <= (1 + tolerance) (d + 1) (and away gap)
  int max_iterations = 20000;
  // Flat or thin sets (thickness below this along their thinnest principal axis) are padded
  // with copies shifted +-min_thickness/2 along that axis so the ellipsoid has volume.
  double min_thickness = 0.02;  // m
};

// Throws std::invalid_argument for fewer than 4 points, non-finite points, or all points equal
// or collinear (no ellipsoid of finite shape encloses a line without an arbitrary width).
EllipsoidPiece MinimumVolumeEnclosingEllipsoid(const std::vector<Vec3>& points,
                                               const MveeOptions& options = {});

}  // namespace auvsim
