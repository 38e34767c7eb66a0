#include "render/plot_geometry.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <variant>

#include "engine/geometry/pose.h"

namespace auvsim {
namespace {

constexpr int kCurveSegments = 72;

Vec3 SpecPosition(const ObstacleSpec& obstacle) {
  return std::visit([](const auto& o) { return o.position; }, obstacle);
}

Polyline2 Ellipse(const Vec2& center, double a, double b) {
  Polyline2 out;
  for (int i = 0; i <= kCurveSegments; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / kCurveSegments;
    out.emplace_back(center.x() + a * std::cos(angle), center.y() + b * std::sin(angle));
  }
  return out;
}

double Cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

}  // namespace

PlacedObstacle PlaceObstacle(const World& world, const RunRecord& record, int index, double time) {
  const ObstacleSpec& spec = world.spec.obstacles.at(index);
  PlacedObstacle placed;
  placed.spec = &spec;
  if (static_cast<size_t>(index) < world.meshes.size()) placed.mesh = world.meshes[index].get();
  placed.position = record.ObstaclePositionAt(index, time, SpecPosition(spec));
  return placed;
}

std::vector<Vec3> WorldVertices(const PlacedObstacle& obstacle) {
  const auto* m = std::get_if<MeshSpec>(obstacle.spec);
  if (!m || !obstacle.mesh) return {};
  const Mat3 rotation = RotationFromEuler(m->orientation);
  std::vector<Vec3> out;
  out.reserve(obstacle.mesh->vertices.size());
  for (const Vec3& v : obstacle.mesh->vertices) out.push_back(rotation * v + obstacle.position);
  return out;
}

Polyline2 ConvexHull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) {
    if (!points.empty()) points.push_back(points.front());
    return points;
  }
  // Andrew's monotone chain: lower hull left to right, then upper hull right to left.
  Polyline2 hull(2 * points.size());
  size_t k = 0;
  for (const Vec2& p : points) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k);  // the last point equals the first: closed
  return hull;
}

Polyline2 FootprintOutline(const PlacedObstacle& obstacle) {
  const Vec2 center = obstacle.position.head<2>();
  if (const auto* e = std::get_if<EllipsoidSpec>(obstacle.spec)) {
    return Ellipse(center, e->radii.x(), e->radii.y());
  }
  if (const auto* c = std::get_if<CylinderSpec>(obstacle.spec)) {
    return Ellipse(center, c->radii.x(), c->radii.y());
  }
  std::vector<Vec2> projected;
  for (const Vec3& v : WorldVertices(obstacle)) projected.push_back(v.head<2>());
  return ConvexHull(std::move(projected));
}

std::vector<Polyline2> CrossSection(const PlacedObstacle& obstacle, double z) {
  const Vec3& p = obstacle.position;
  if (const auto* e = std::get_if<EllipsoidSpec>(obstacle.spec)) {
    const double dz = (z - p.z()) / e->radii.z();
    if (std::abs(dz) >= 1.0) return {};
    const double scale = std::sqrt(1.0 - dz * dz);
    return {Ellipse(p.head<2>(), scale * e->radii.x(), scale * e->radii.y())};
  }
  if (const auto* c = std::get_if<CylinderSpec>(obstacle.spec)) {
    if (std::abs(z - p.z()) > 0.5 * c->height) return {};
    return {Ellipse(p.head<2>(), c->radii.x(), c->radii.y())};
  }
  std::vector<Polyline2> segments;
  const std::vector<Vec3> vertices = WorldVertices(obstacle);
  if (vertices.empty()) return segments;
  for (const auto& triangle : obstacle.mesh->triangles) {
    Polyline2 crossing;
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = vertices[triangle[k]];
      const Vec3& b = vertices[triangle[(k + 1) % 3]];
      // Half-open test so a vertex lying on the plane is counted by one edge only.
      if ((a.z() <= z) != (b.z() <= z)) {
        const double s = (z - a.z()) / (b.z() - a.z());
        crossing.push_back((a + s * (b - a)).head<2>());
      }
    }
    if (crossing.size() == 2) segments.push_back(std::move(crossing));
  }
  return segments;
}

std::optional<std::pair<double, double>> VerticalExtent(const PlacedObstacle& obstacle,
                                                        const Vec2& xy) {
  const Vec3& p = obstacle.position;
  if (const auto* e = std::get_if<EllipsoidSpec>(obstacle.spec)) {
    const double dx = (xy.x() - p.x()) / e->radii.x(), dy = (xy.y() - p.y()) / e->radii.y();
    const double inside = 1.0 - dx * dx - dy * dy;
    if (inside <= 0.0) return std::nullopt;
    const double half = e->radii.z() * std::sqrt(inside);
    return std::pair(p.z() - half, p.z() + half);
  }
  if (const auto* c = std::get_if<CylinderSpec>(obstacle.spec)) {
    const double dx = (xy.x() - p.x()) / c->radii.x(), dy = (xy.y() - p.y()) / c->radii.y();
    if (dx * dx + dy * dy >= 1.0) return std::nullopt;
    return std::pair(p.z() - 0.5 * c->height, p.z() + 0.5 * c->height);
  }
  const std::vector<Vec3> vertices = WorldVertices(obstacle);
  if (vertices.empty()) return std::nullopt;
  double top = INFINITY, bottom = -INFINITY;
  for (const auto& triangle : obstacle.mesh->triangles) {
    const Vec3 &a = vertices[triangle[0]], &b = vertices[triangle[1]], &c = vertices[triangle[2]];
    // Barycentric coordinates of xy in the triangle's projection.
    const double det = Cross(a.head<2>(), b.head<2>(), c.head<2>());
    if (std::abs(det) < 1e-12) continue;  // seen edge-on from above
    const double wb = Cross(a.head<2>(), xy, c.head<2>()) / det;
    const double wc = Cross(a.head<2>(), b.head<2>(), xy) / det;
    const double wa = 1.0 - wb - wc;
    if (wa < 0.0 || wb < 0.0 || wc < 0.0) continue;
    const double z = wa * a.z() + wb * b.z() + wc * c.z();
    top = std::min(top, z);
    bottom = std::max(bottom, z);
  }
  if (!(top <= bottom)) return std::nullopt;
  return std::pair(top, bottom);
}

std::pair<double, double> DepthRange(const PlacedObstacle& obstacle) {
  const Vec3& p = obstacle.position;
  if (const auto* e = std::get_if<EllipsoidSpec>(obstacle.spec)) {
    return {p.z() - e->radii.z(), p.z() + e->radii.z()};
  }
  if (const auto* c = std::get_if<CylinderSpec>(obstacle.spec)) {
    return {p.z() - 0.5 * c->height, p.z() + 0.5 * c->height};
  }
  double top = p.z(), bottom = p.z();
  const std::vector<Vec3> vertices = WorldVertices(obstacle);
  if (!vertices.empty()) top = INFINITY, bottom = -INFINITY;
  for (const Vec3& v : vertices) top = std::min(top, v.z()), bottom = std::max(bottom, v.z());
  return {top, bottom};
}

std::vector<Polyline3> Wireframe(const PlacedObstacle& obstacle, size_t max_mesh_edges) {
  const Vec3& p = obstacle.position;
  std::vector<Polyline3> lines;
  const auto ring = [&](double a, double b, double z) {
    Polyline3 line;
    for (int i = 0; i <= kCurveSegments; ++i) {
      const double angle = 2.0 * std::numbers::pi * i / kCurveSegments;
      line.emplace_back(p.x() + a * std::cos(angle), p.y() + b * std::sin(angle), z);
    }
    return line;
  };
  if (const auto* e = std::get_if<EllipsoidSpec>(obstacle.spec)) {
    const Vec3& r = e->radii;
    for (int k = -2; k <= 2; ++k) {  // parallels at 30 degree steps of latitude
      const double latitude = k * std::numbers::pi / 6.0;
      lines.push_back(ring(r.x() * std::cos(latitude), r.y() * std::cos(latitude),
                           p.z() + r.z() * std::sin(latitude)));
    }
    for (int k = 0; k < 6; ++k) {  // meridians every 30 degrees of longitude
      const double longitude = k * std::numbers::pi / 6.0;
      Polyline3 meridian;
      for (int i = 0; i <= kCurveSegments; ++i) {
        const double a = 2.0 * std::numbers::pi * i / kCurveSegments;
        meridian.emplace_back(p.x() + r.x() * std::cos(a) * std::cos(longitude),
                              p.y() + r.y() * std::cos(a) * std::sin(longitude),
                              p.z() + r.z() * std::sin(a));
      }
      lines.push_back(std::move(meridian));
    }
    return lines;
  }
  if (const auto* c = std::get_if<CylinderSpec>(obstacle.spec)) {
    const double half = 0.5 * c->height;
    lines.push_back(ring(c->radii.x(), c->radii.y(), p.z() - half));
    lines.push_back(ring(c->radii.x(), c->radii.y(), p.z() + half));
    for (int k = 0; k < 8; ++k) {
      const double angle = k * std::numbers::pi / 4.0;
      const Vec3 rim(p.x() + c->radii.x() * std::cos(angle), p.y() + c->radii.y() * std::sin(angle),
                     0.0);
      lines.push_back({Vec3(rim.x(), rim.y(), p.z() - half), Vec3(rim.x(), rim.y(), p.z() + half)});
    }
    return lines;
  }
  const std::vector<Vec3> vertices = WorldVertices(obstacle);
  if (vertices.empty()) return lines;
  // Each undirected edge with the normals of the faces that share it.
  std::map<std::pair<int, int>, std::vector<Vec3>> edges;
  for (const auto& t : obstacle.mesh->triangles) {
    const Vec3 normal =
        (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).normalized();
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}].push_back(normal);
    }
  }
  const bool all_edges = edges.size() <= max_mesh_edges;
  const double crease_cos = std::cos(25.0 * std::numbers::pi / 180.0);
  for (const auto& [edge, normals] : edges) {
    const bool crease = normals.size() != 2 || normals[0].dot(normals[1]) < crease_cos;
    if (all_edges || crease) lines.push_back({vertices[edge.first], vertices[edge.second]});
  }
  return lines;
}

}  // namespace auvsim
