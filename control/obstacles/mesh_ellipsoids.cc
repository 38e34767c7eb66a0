#include "control/obstacles/mesh_ellipsoids.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace auvsim {
namespace {

struct Piece {
  std::vector<int> triangles;
  EllipsoidPiece ellipsoid;
  double conservatism = 0.0;
  double overhang = 0.0;  // m, how far the ellipsoid reaches beyond the points along its axes
};

Piece Fit(const TriangleMesh& mesh, std::vector<int> triangles, const MveeOptions& options) {
  std::vector<char> used(mesh.vertices.size(), 0);
  std::vector<Vec3> points;
  for (int t : triangles)
    for (int v : mesh.triangles[t])
      if (!used[v]) used[v] = 1, points.push_back(mesh.vertices[v]);
  Piece piece;
  piece.triangles = std::move(triangles);
  piece.ellipsoid = MinimumVolumeEnclosingEllipsoid(points, options);
  // Hull of the points as the MVEE saw them (thin pieces padded to min_thickness).
  const ConvexHull hull = ComputeConvexHull(points);
  const Mat3 a = piece.ellipsoid.rotation;
  double thickness = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec3& p : points)
      lo = std::min(lo, a.col(k).dot(p)), hi = std::max(hi, a.col(k).dot(p));
    thickness = std::min(thickness, hi - lo);
    piece.overhang = std::max(piece.overhang, piece.ellipsoid.radii[k] - 0.5 * (hi - lo));
  }
  double hull_volume = hull.volume;
  if (thickness < options.min_thickness) {
    // Flat piece: its padded hull is the flat hull swept by min_thickness.
    double area = 0.0;
    for (int t : piece.triangles) {
      const auto& tri = mesh.triangles[t];
      area += 0.5 * (mesh.vertices[tri[1]] - mesh.vertices[tri[0]])
                        .cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]])
                        .norm();
    }
    hull_volume = std::max(hull_volume, area * options.min_thickness);
  }
  piece.conservatism = hull_volume > 0.0 ? piece.ellipsoid.Volume() / hull_volume
                                         : std::numeric_limits<double>::infinity();
  return piece;
}

std::pair<std::vector<int>, std::vector<int>> Split(const TriangleMesh& mesh,
                                                    const std::vector<int>& triangles) {
  std::vector<Vec3> centroids;
  Vec3 mean = Vec3::Zero();
  for (int t : triangles) {
    const auto& tri = mesh.triangles[t];
    centroids.push_back((mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) /
                        3);
    mean += centroids.back();
  }
  mean /= static_cast<double>(centroids.size());
  Mat3 cov = Mat3::Zero();
  for (const Vec3& c : centroids) cov += (c - mean) * (c - mean).transpose();
  const Vec3 axis = Eigen::SelfAdjointEigenSolver<Mat3>(cov).eigenvectors().col(2);
  std::vector<int> order(triangles.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  const size_t half = order.size() / 2;
  std::nth_element(order.begin(), order.begin() + half, order.end(),
                   [&](int x, int y) { return centroids[x].dot(axis) < centroids[y].dot(axis); });
  std::pair<std::vector<int>, std::vector<int>> out;
  for (size_t i = 0; i < order.size(); ++i)
    (i < half ? out.first : out.second).push_back(triangles[order[i]]);
  return out;
}

}  // namespace

MeshEllipsoids DecomposeMesh(const TriangleMesh& mesh, const MeshDecompositionOptions& options) {
  if (mesh.triangles.empty())
    throw std::invalid_argument("DecomposeMesh: mesh '" + mesh.source + "' has no triangles");
  std::vector<int> all(mesh.triangles.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  std::vector<Piece> pieces{Fit(mesh, all, options.mvee)};
  // Split the most conservative piece until all pass or the budget is used.
  while (static_cast<int>(pieces.size()) < options.max_pieces) {
    int worst = -1;
    double worst_excess = 1.0;
    for (size_t i = 0; i < pieces.size(); ++i) {
      const Piece& p = pieces[i];
      if (static_cast<int>(p.triangles.size()) < 2 * options.min_triangles) continue;
      const double excess =
          std::max(p.conservatism / options.max_conservatism, p.overhang / options.max_overhang);
      if (excess > worst_excess) worst = static_cast<int>(i), worst_excess = excess;
    }
    if (worst < 0) break;
    auto [left, right] = Split(mesh, pieces[worst].triangles);
    Piece a = Fit(mesh, std::move(left), options.mvee);
    Piece b = Fit(mesh, std::move(right), options.mvee);
    pieces[worst] = std::move(a);
    pieces.push_back(std::move(b));
  }
  MeshEllipsoids out;
  out.triangle_piece.assign(mesh.triangles.size(), -1);
  for (size_t i = 0; i < pieces.size(); ++i) {
    out.pieces.push_back(pieces[i].ellipsoid);
    out.conservatism.push_back(pieces[i].conservatism);
    out.overhang.push_back(pieces[i].overhang);
    for (int t : pieces[i].triangles) out.triangle_piece[t] = static_cast<int>(i);
  }
  return out;
}

EllipsoidPiece TransformPiece(const EllipsoidPiece& piece, const Mat3& rotation,
                              const Vec3& position) {
  EllipsoidPiece out = piece;
  out.center = rotation * piece.center + position;
  out.rotation = rotation * piece.rotation;
  return out;
}

std::vector<EllipsoidPiece> PiecesNearPath(const std::vector<EllipsoidPiece>& mesh_pieces,
                                           const Mat3& rotation, const Vec3& position,
                                           const std::vector<Vec3>& path, double range,
                                           int max_pieces) {
  std::vector<std::pair<double, EllipsoidPiece>> near;
  for (const EllipsoidPiece& piece : mesh_pieces) {
    const EllipsoidPiece world = TransformPiece(piece, rotation, position);
    double gap = std::numeric_limits<double>::infinity();
    for (const Vec3& p : path)
      gap = std::min(gap, (p - world.center).norm() - world.radii.maxCoeff());
    if (gap < range) near.emplace_back(gap, world);
  }
  std::sort(near.begin(), near.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<EllipsoidPiece> out;
  for (const auto& [gap, piece] : near) {
    if (static_cast<int>(out.size()) >= max_pieces) break;
    out.push_back(piece);
  }
  return out;
}

}  // namespace auvsim
