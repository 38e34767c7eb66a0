#include "engine/geometry/myring_hull.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace auvsim {
namespace {

// Station spacing dense where the profile curves (nose and tail), cosine-clustered at the ends.
std::vector<double> ProfileStations(const MyringProfile& profile, int segments) {
  const int nose_segments = std::max(3, segments * 3 / 10);
  const int tail_segments = std::max(3, segments - nose_segments - 1);
  std::vector<double> stations;
  for (int i = 0; i <= nose_segments; ++i) {
    const double s = static_cast<double>(i) / nose_segments;
    // sin spacing: fine near the blunt nose tip, coarse where the nose meets the midbody
    stations.push_back(profile.NoseLength() * std::sin(0.5 * std::numbers::pi * s));
  }
  const double tail_start = profile.NoseLength() + profile.b;
  for (int i = 0; i <= tail_segments; ++i) {
    stations.push_back(tail_start + profile.TailLength() * static_cast<double>(i) / tail_segments);
  }
  return stations;
}

void AddBox(const Vec3& lo, const Vec3& hi, TriangleMesh* mesh) {
  // Each face gets its own four vertices so a normal-averaging renderer keeps the edges sharp.
  const auto add_face = [mesh](const Vec3& origin, const Vec3& u, const Vec3& v) {
    const int base = static_cast<int>(mesh->vertices.size());
    mesh->vertices.push_back(origin);
    mesh->vertices.push_back(origin + u);
    mesh->vertices.push_back(origin + u + v);
    mesh->vertices.push_back(origin + v);
    mesh->triangles.push_back({base, base + 1, base + 2});
    mesh->triangles.push_back({base, base + 2, base + 3});
  };
  const Vec3 size = hi - lo;
  const Vec3 dx(size.x(), 0, 0), dy(0, size.y(), 0), dz(0, 0, size.z());
  // u x v points outward on every face.
  add_face(lo, dz, dy);       // -x
  add_face(lo + dx, dy, dz);  // +x
  add_face(lo, dx, dz);       // -y
  add_face(lo + dy, dz, dx);  // +y
  add_face(lo, dy, dx);       // -z
  add_face(lo + dz, dx, dy);  // +z
}

void Append(const TriangleMesh& part, const Eigen::Isometry3d& pose, TriangleMesh* mesh) {
  const int base = static_cast<int>(mesh->vertices.size());
  for (const Vec3& v : part.vertices) mesh->vertices.push_back(pose * v);
  for (const auto& t : part.triangles) {
    mesh->triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
}

}  // namespace

double MyringProfile::Radius(double x) const {
  const double nose = NoseLength();
  const double tail_start = nose + b;
  if (x < 0.0 || x > Length()) return 0.0;
  if (x < nose) {
    const double s = (x + a_offset - a) / a;
    return 0.5 * d * std::pow(std::max(0.0, 1.0 - s * s), 1.0 / n);
  }
  if (x <= tail_start) return 0.5 * d;
  const double xi = x - tail_start;
  const double t = std::tan(theta);
  return 0.5 * d - (3.0 * d / (2.0 * c * c) - t / c) * xi * xi +
         (d / (c * c * c) - t / (c * c)) * xi * xi * xi;
}

TriangleMesh MakeMyringHullMesh(const Remus100Geometry& geometry, const HullMeshOptions& options) {
  const MyringProfile& profile = geometry.profile;
  const std::vector<double> stations = ProfileStations(profile, options.profile_segments);
  const int radial = std::max(3, options.radial_segments);
  const int rings = static_cast<int>(stations.size());

  TriangleMesh mesh;
  mesh.source = "procedural:myring_hull";
  const auto ring_point = [&](double x_from_nose, int j) {
    const double phi = 2.0 * std::numbers::pi * j / radial;
    const double r = profile.Radius(x_from_nose);
    return Vec3(geometry.cb_from_nose - x_from_nose, r * std::cos(phi), r * std::sin(phi));
  };
  for (double station : stations) {
    for (int j = 0; j < radial; ++j) mesh.vertices.push_back(ring_point(station, j));
  }
  const auto index = [radial](int ring, int j) { return ring * radial + (j % radial); };
  for (int i = 0; i + 1 < rings; ++i) {
    for (int j = 0; j < radial; ++j) {
      mesh.triangles.push_back({index(i, j), index(i + 1, j), index(i, j + 1)});
      mesh.triangles.push_back({index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  }
  // Flat caps on the truncated nose and tail, with their own vertices (sharp rim).
  const auto add_cap = [&](double station, bool facing_forward) {
    const int centre = static_cast<int>(mesh.vertices.size());
    mesh.vertices.push_back(Vec3(geometry.cb_from_nose - station, 0, 0));
    for (int j = 0; j < radial; ++j) mesh.vertices.push_back(ring_point(station, j));
    for (int j = 0; j < radial; ++j) {
      const int a = centre + 1 + j, b = centre + 1 + (j + 1) % radial;
      if (facing_forward) {
        mesh.triangles.push_back({centre, a, b});
      } else {
        mesh.triangles.push_back({centre, b, a});
      }
    }
  };
  add_cap(stations.front(), true);
  add_cap(stations.back(), false);
  return mesh;
}

TriangleMesh MakeFinMesh(const FinGeometry& fin) {
  TriangleMesh mesh;
  mesh.source = "procedural:fin";
  const double chord = fin.Chord();
  AddBox(Vec3(-0.75 * chord, -0.5 * fin.thickness, 0.0),
         Vec3(0.25 * chord, 0.5 * fin.thickness, fin.span), &mesh);
  return mesh;
}

Eigen::Isometry3d FinPose(const Remus100Geometry& geometry, FinPlacement placement,
                          double deflection) {
  // Columns: where the fin's local x, y, z axes point in the body frame (z = span direction).
  Mat3 mount = Mat3::Zero();
  bool is_rudder = false;
  switch (placement) {
    case FinPlacement::kUpperRudder:
      mount.col(2) = -Vec3::UnitZ();
      is_rudder = true;
      break;
    case FinPlacement::kLowerRudder:
      mount.col(2) = Vec3::UnitZ();
      is_rudder = true;
      break;
    case FinPlacement::kPortStern:
      mount.col(2) = -Vec3::UnitY();
      break;
    case FinPlacement::kStarboardStern:
      mount.col(2) = Vec3::UnitY();
      break;
  }
  mount.col(0) = Vec3::UnitX();
  mount.col(1) = mount.col(2).cross(mount.col(0));

  // Root at the hull radius under the trailing edge, so the plate never floats off the
  // tapering tail (its forward part sinks slightly into the hull).
  const double trailing_from_nose =
      geometry.cb_from_nose - geometry.fin.x_post + 0.75 * geometry.fin.Chord();
  const double root = geometry.profile.Radius(trailing_from_nose);
  const Vec3 axis = is_rudder ? Vec3::UnitZ() : Vec3::UnitY();

  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translate(Vec3(geometry.fin.x_post, 0, 0));
  pose.rotate(Eigen::AngleAxisd(deflection, axis));
  pose.rotate(mount);
  pose.translate(Vec3(0, 0, root));
  return pose;
}

TriangleMesh MakeRemus100Mesh(double rudder, double stern, const Remus100Geometry& geometry,
                              const HullMeshOptions& options) {
  TriangleMesh mesh = MakeMyringHullMesh(geometry, options);
  mesh.source = "procedural:remus100";
  const TriangleMesh fin = MakeFinMesh(geometry.fin);
  for (FinPlacement placement : kAllFins) {
    const bool is_rudder =
        placement == FinPlacement::kUpperRudder || placement == FinPlacement::kLowerRudder;
    Append(fin, FinPose(geometry, placement, is_rudder ? rudder : stern), &mesh);
  }
  return mesh;
}

}  // namespace auvsim
