#include "control/obstacles/mesh_constraints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "control/obstacles/inflation.h"
#include "engine/geometry/pose.h"

namespace auvsim {
namespace {

// Shrinks the axis-aligned ellipsoid (centre, radii) about its centre until the farthest point
// lies on it; the points must already be inside.
Vec3 ShrinkToPoints(const Vec3& center, const Vec3& radii, const std::vector<Vec3>& points) {
  double level = 0.0;
  for (const Vec3& p : points)
    level = std::max(level, (p - center).cwiseQuotient(radii).squaredNorm());
  return level > 0.0 ? Vec3(radii * std::min(1.0, std::sqrt(level))) : radii;
}

double Product(const Vec3& v) { return v.x() * v.y() * v.z(); }

}  // namespace

MeshConstraintSet::MeshConstraintSet(const World& world, double grow,
                                     const MeshDecompositionOptions& options) {
  if (!(grow >= 0.0)) throw std::invalid_argument("MeshConstraintSet: grow must be >= 0");
  by_obstacle_.resize(world.spec.obstacles.size());
  for (size_t i = 0; i < world.spec.obstacles.size(); ++i) {
    const auto* spec = std::get_if<MeshSpec>(&world.spec.obstacles[i]);
    if (spec == nullptr) continue;
    if (i >= world.meshes.size() || world.meshes[i] == nullptr)
      throw std::invalid_argument("MeshConstraintSet: obstacle " + std::to_string(i) +
                                  " is a mesh but the world has not loaded it");
    const TriangleMesh& mesh = *world.meshes[i];
    const MeshEllipsoids decomposition = DecomposeMesh(mesh, options);
    const Mat3 rotation = RotationFromEuler(spec->orientation);
    // NED vertices (relative to the mesh position) of each piece.
    std::vector<std::vector<Vec3>> points(decomposition.pieces.size());
    std::vector<std::vector<char>> seen(decomposition.pieces.size(),
                                        std::vector<char>(mesh.vertices.size(), 0));
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const int piece = decomposition.triangle_piece[t];
      for (int v : mesh.triangles[t]) {
        if (seen[piece][v]) continue;
        seen[piece][v] = 1;
        points[piece].push_back(rotation * mesh.vertices[v]);
      }
    }
    const double min_half = 0.5 * options.mvee.min_thickness;
    for (size_t k = 0; k < decomposition.pieces.size(); ++k) {
      const EllipsoidPiece oriented =
          TransformPiece(decomposition.pieces[k], rotation, Vec3::Zero());
      const EllipsoidPiece aligned = AxisAlignedEnclosure(oriented);
      const Vec3 radii_a = ShrinkToPoints(aligned.center, aligned.radii, points[k]);
      // The ellipsoid through the corners of the bounding box: semi-axes sqrt(3) half-widths.
      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
      for (const Vec3& p : points[k]) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      const Vec3 box_center = 0.5 * (lo + hi);
      const Vec3 box_radii =
          (std::sqrt(3.0) * 0.5 * (hi - lo)).cwiseMax(Vec3::Constant(std::sqrt(3.0) * min_half));
      const Vec3 radii_b = ShrinkToPoints(box_center, box_radii, points[k]);
      MeshConstraintPiece piece;
      piece.obstacle = static_cast<int>(i);
      piece.piece = static_cast<int>(pieces_.size());
      const bool box_smaller = Product(radii_b) < Product(radii_a);
      piece.offset = box_smaller ? box_center : aligned.center;
      const Vec3 radii = box_smaller ? radii_b : radii_a;
      piece.enclosure_ratio = Product(radii) / Product(oriented.radii);
      const Eigen::VectorXd inflated = InflateEllipsoid(Eigen::VectorXd(radii), grow);
      piece.radii = Vec3(inflated[0], inflated[1], inflated[2]);
      by_obstacle_[i].push_back(piece.piece);
      pieces_.push_back(piece);
    }
  }
}

std::vector<PlacedMeshPiece> MeshConstraintSet::Select(const std::vector<Vec3>& mesh_positions,
                                                       const std::vector<Vec3>& path, double range,
                                                       int max_pieces, bool depth_band) const {
  if (path.empty()) throw std::invalid_argument("MeshConstraintSet::Select: empty path");
  if (mesh_positions.size() < by_obstacle_.size())
    throw std::invalid_argument("MeshConstraintSet::Select: one position per obstacle expected");
  std::vector<std::pair<double, PlacedMeshPiece>> near;
  for (size_t i = 0; i < by_obstacle_.size(); ++i) {
    for (int index : by_obstacle_[i]) {
      const MeshConstraintPiece& piece = pieces_[index];
      const Vec3 center = mesh_positions[i] + piece.offset;
      if (depth_band && std::abs(path[0].z() - center.z()) > piece.radii.z()) continue;
      // A lower bound of the distance from the path to the inflated piece: the larger of
      // PiecesNearPath's bounding-sphere gap and the level-set gap (sqrt(level) - 1) * min radius.
      double gap = std::numeric_limits<double>::infinity();
      for (const Vec3& p : path) {
        const Vec3 d = p - center;
        const double sphere = d.norm() - piece.radii.maxCoeff();
        const double level =
            (std::sqrt(d.cwiseQuotient(piece.radii).squaredNorm()) - 1.0) * piece.radii.minCoeff();
        gap = std::min(gap, std::max(sphere, level));
      }
      if (gap < range) near.push_back({gap, PlacedMeshPiece{&piece, center}});
    }
  }
  std::stable_sort(near.begin(), near.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<PlacedMeshPiece> out;
  for (const auto& entry : near) {
    if (static_cast<int>(out.size()) >= max_pieces) break;
    out.push_back(entry.second);
  }
  return out;
}

}  // namespace auvsim
