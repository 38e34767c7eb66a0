#include "control/obstacles/mesh_constraints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include <Eigen/Eigenvalues>

#include "control/obstacles/inflation.h"
#include "engine/geometry/pose.h"

namespace auvsim {
namespace {

// The shadow on the horizontal plane of the ellipsoid (axes, radii): the ellipse of the x-y block
// of its covariance-like matrix axes diag(radii^2) axes^T, which contains every horizontal cross
// section. Returns its axes (a turn about z) and radii, with the vertical half extent as z.
std::pair<Mat3, Vec3> HorizontalShadow(const Mat3& axes, const Vec3& radii) {
  const Mat3 sigma = axes * radii.cwiseProduct(radii).asDiagonal() * axes.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(sigma.topLeftCorner<2, 2>());
  Eigen::Matrix2d v = eig.eigenvectors();
  if (v.determinant() < 0.0) v.col(1) = -v.col(1);
  Mat3 shadow_axes = Mat3::Identity();
  shadow_axes.topLeftCorner<2, 2>() = v;
  const Eigen::Vector2d r = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return {shadow_axes, Vec3(r.x(), r.y(), std::sqrt(sigma(2, 2)))};
}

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
    for (size_t k = 0; k < decomposition.pieces.size(); ++k) {
      const EllipsoidPiece oriented =
          TransformPiece(decomposition.pieces[k], rotation, Vec3::Zero());
      MeshConstraintPiece piece;
      piece.obstacle = static_cast<int>(i);
      piece.piece = static_cast<int>(pieces_.size());
      piece.offset = oriented.center;
      piece.axes = oriented.rotation;
      const Eigen::VectorXd inflated = InflateEllipsoid(Eigen::VectorXd(oriented.radii), grow);
      piece.radii = Vec3(inflated[0], inflated[1], inflated[2]);
      std::tie(piece.planar_axes, piece.planar_radii) = HorizontalShadow(piece.axes, piece.radii);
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
      if (depth_band && std::abs(path[0].z() - center.z()) > piece.planar_radii.z()) continue;
      // A lower bound of the distance from the path to the inflated piece: the larger of
      // PiecesNearPath's bounding-sphere gap and the level-set gap (sqrt(level) - 1) * min radius.
      double gap = std::numeric_limits<double>::infinity();
      for (const Vec3& p : path) {
        const double sphere = (p - center).norm() - piece.radii.maxCoeff();
        const double level = (std::sqrt(piece.Level(center, p)) - 1.0) * piece.radii.minCoeff();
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
