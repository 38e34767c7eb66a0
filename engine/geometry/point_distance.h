#pragma once
// Exact signed distance from a point to an axis-aligned ellipsoid or ellipse and to a vertical
// elliptic cylinder, with the nearest surface point. Follows D. Eberly, "Distance from a Point
// to an Ellipse, an Ellipsoid, or a Hyperellipsoid" (2013): reduce to the first octant and
// sorted semi-axes, then find the root of a convex decreasing function, here by bracketed
// Newton (monotone from the left), with Eberly's closed forms on the coordinate planes.

#include <Eigen/Core>

#include "engine/common/types.h"

namespace auvsim {

struct PointDistance {
  double signed_distance = 0.0;  // negative inside
  Vec3 nearest = Vec3::Zero();   // nearest point on the surface (same frame as the query)
};

struct PointDistance2 {
  double signed_distance = 0.0;
  Eigen::Vector2d nearest = Eigen::Vector2d::Zero();
};

// Ellipsoid centred at the origin with semi-axes `radii` along x, y, z (all > 0).
PointDistance EllipsoidPointDistance(const Vec3& radii, const Vec3& p);

// Ellipse centred at the origin with semi-axes `radii` along x, y (all > 0).
PointDistance2 EllipsePointDistance(const Eigen::Vector2d& radii, const Eigen::Vector2d& p);

// Solid vertical elliptic cylinder centred at the origin: ellipse `radii` in x-y, z in
// [-half_height, half_height].
PointDistance EllipticCylinderPointDistance(const Eigen::Vector2d& radii, double half_height,
                                            const Vec3& p);

}  // namespace auvsim
