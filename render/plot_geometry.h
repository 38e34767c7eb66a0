#pragma once
// Obstacle geometry the plots draw (render/plots.cc): where an obstacle is at a time, its
// horizontal footprint, its cut by a horizontal plane, its vertical extent above a point and a
// 3-D wireframe. Ellipsoids and cylinders exactly (as sampled curves), meshes from their
// triangles in the world frame.

#include <optional>
#include <utility>
#include <vector>

#include "engine/geometry/triangle_mesh.h"
#include "engine/record/run_record.h"
#include "engine/world/world.h"

namespace auvsim {

using Vec2 = Eigen::Vector2d;
using Polyline2 = std::vector<Vec2>;
using Polyline3 = std::vector<Vec3>;

// One obstacle at one position.
struct PlacedObstacle {
  const ObstacleSpec* spec = nullptr;
  const TriangleMesh* mesh = nullptr;  // mesh obstacles; null when the mesh is not loaded
  Vec3 position = Vec3::Zero();        // NED centre (mesh: origin of its frame)
};

// Obstacle `index` of the world at `time`: its recorded position when it moves, else the spec's.
PlacedObstacle PlaceObstacle(const World& world, const RunRecord& record, int index, double time);

// Vertices in NED of a placed mesh obstacle (empty for other kinds or an unloaded mesh).
std::vector<Vec3> WorldVertices(const PlacedObstacle& obstacle);

// The closed outline of the obstacle's projection on the x-y plane (first point repeated at
// the end): an ellipse for ellipsoids and cylinders, the convex hull of the projected vertices
// for meshes (the outline of the mesh's shadow seen from above, exact for convex meshes).
Polyline2 FootprintOutline(const PlacedObstacle& obstacle);

// The obstacle cut by the horizontal plane at depth z: closed curves for ellipsoids and
// cylinders, one two-point segment per crossing triangle for meshes; empty when the plane
// misses it.
std::vector<Polyline2> CrossSection(const PlacedObstacle& obstacle, double z);

// The depths [top, bottom] (NED z, top <= bottom) that the obstacle spans on the vertical line
// through `xy`, or nullopt when the line misses it.
std::optional<std::pair<double, double>> VerticalExtent(const PlacedObstacle& obstacle,
                                                        const Vec2& xy);

// The obstacle's depth range [top, bottom] over its whole body.
std::pair<double, double> DepthRange(const PlacedObstacle& obstacle);

// Polylines drawing the obstacle in 3-D: meridians and parallels of an ellipsoid, rims and
// verticals of a cylinder, the edges of a mesh (every edge up to `max_mesh_edges`, beyond that
// only the crease and boundary edges, where neighbouring faces bend by more than 25 degrees).
std::vector<Polyline3> Wireframe(const PlacedObstacle& obstacle, size_t max_mesh_edges = 4000);

// Convex hull of points (counter-clockwise, closed: first point repeated at the end).
Polyline2 ConvexHull(std::vector<Vec2> points);

}  // namespace auvsim
