#include "control/obstacles/mvee.h"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace auvsim {

Mat3 EllipsoidPiece::Shape() const {
  return rotation * radii.cwiseProduct(radii).cwiseInverse().asDiagonal() * rotation.transpose();
}

double EllipsoidPiece::Volume() const { return 4.0 / 3.0 * 3.14159265358979323846 * radii.prod(); }

ConvexHull ComputeConvexHull(const std::vector<Vec3>& points) {
  ConvexHull hull;
  if (points.size() < 4) {
    hull.vertices = points;
    return hull;
  }
  btConvexHullComputer computer;
  computer.compute(points.front().data(), static_cast<int>(sizeof(Vec3)),
                   static_cast<int>(points.size()), 0.0, 0.0);
  // Bullet computes on an integer grid; take the exact input points back.
  for (int i = 0; i < computer.vertices.size(); ++i)
    hull.vertices.push_back(points[computer.original_vertex_index[i]]);
  // Volume: fan-triangulate each (planar, counter-clockwise) face against the first vertex.
  const Vec3 origin = hull.vertices.empty() ? Vec3::Zero() : hull.vertices.front();
  double volume6 = 0.0;
  for (int f = 0; f < computer.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &computer.edges[computer.faces[f]];
    const Vec3 a = hull.vertices[first->getSourceVertex()] - origin;
    for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace(); e != first;
         e = e->getNextEdgeOfFace()) {
      if (e->getTargetVertex() == first->getSourceVertex()) break;
      const Vec3 b = hull.vertices[e->getSourceVertex()] - origin;
      const Vec3 c = hull.vertices[e->getTargetVertex()] - origin;
      volume6 += a.dot(b.cross(c));
    }
  }
  hull.volume = std::abs(volume6) / 6.0;
  return hull;
}

EllipsoidPiece MinimumVolumeEnclosingEllipsoid(const std::vector<Vec3>& input,
                                               const MveeOptions& options) {
  if (input.size() < 4)
    throw std::invalid_argument("MVEE: needs at least 4 points, got " +
                                std::to_string(input.size()));
  for (const Vec3& p : input)
    if (!p.allFinite()) throw std::invalid_argument("MVEE: non-finite point");

  // Principal axes decide flatness; pad thin sets so the problem is well posed.
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : input) mean += p;
  mean /= static_cast<double>(input.size());
  Mat3 cov = Mat3::Zero();
  for (const Vec3& p : input) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> pca(cov);  // ascending eigenvalues
  auto extent_along = [&](const Vec3& axis) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec3& p : input) {
      const double s = axis.dot(p);
      lo = std::min(lo, s);
      hi = std::max(hi, s);
    }
    return hi - lo;
  };
  if (extent_along(pca.eigenvectors().col(1)) < options.min_thickness)
    throw std::invalid_argument("MVEE: points are (nearly) collinear or coincident");
  std::vector<Vec3> points = input;
  const Vec3 thin = pca.eigenvectors().col(0);
  if (extent_along(thin) < options.min_thickness) {
    points.clear();
    for (const Vec3& p : input) {
      points.push_back(p + 0.5 * options.min_thickness * thin);
      points.push_back(p - 0.5 * options.min_thickness * thin);
    }
  }
  // Only hull vertices can carry weight.
  const std::vector<Vec3> all_points = points;
  const ConvexHull hull = ComputeConvexHull(points);
  if (hull.vertices.size() >= 4) points = hull.vertices;

  const int n = static_cast<int>(points.size());
  constexpr int d = 3;
  // Kumar-Yildirim core set: the extreme points along the principal axes share the weight.
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < 3; ++k) {
    const Vec3 axis = pca.eigenvectors().col(k);
    int lo = 0, hi = 0;
    for (int i = 0; i < n; ++i) {
      if (points[i].dot(axis) < points[lo].dot(axis)) lo = i;
      if (points[i].dot(axis) > points[hi].dot(axis)) hi = i;
    }
    u[lo] += 1.0;
    u[hi] += 1.0;
  }
  u /= u.sum();

  Eigen::VectorXd m(n);
  auto compute_m = [&]() {
    Eigen::Matrix4d x = Eigen::Matrix4d::Zero();
    for (int i = 0; i < n; ++i) {
      if (u[i] == 0.0) continue;
      Eigen::Vector4d q;
      q << points[i], 1.0;
      x += u[i] * q * q.transpose();
    }
    const Eigen::LDLT<Eigen::Matrix4d> ldlt(x);
    for (int i = 0; i < n; ++i) {
      Eigen::Vector4d q;
      q << points[i], 1.0;
      m[i] = q.dot(ldlt.solve(q));
    }
  };
  for (int iter = 0; iter < options.max_iterations; ++iter) {
    compute_m();
    int plus = 0, minus = -1;
    for (int i = 0; i < n; ++i) {
      if (m[i] > m[plus]) plus = i;
      if (u[i] > 0.0 && (minus < 0 || m[i] < m[minus])) minus = i;
    }
    const double gap_plus = m[plus] / (d + 1) - 1.0;
    const double gap_minus = 1.0 - m[minus] / (d + 1);
    if (gap_plus <= options.tolerance && gap_minus <= options.tolerance) break;
    if (gap_plus >= gap_minus) {  // Khachiyan step toward the farthest point
      const double step = (m[plus] - d - 1) / ((d + 1) * (m[plus] - 1));
      u *= 1.0 - step;
      u[plus] += step;
    } else {  // Todd-Yildirim away step from the least useful support point
      const double step =
          std::min((d + 1 - m[minus]) / ((d + 1) * (m[minus] - 1)), u[minus] / (1.0 - u[minus]));
      u *= 1.0 + step;
      u[minus] -= step;
      u[minus] = std::max(0.0, u[minus]);
    }
  }
  compute_m();

  Vec3 c = Vec3::Zero();
  for (int i = 0; i < n; ++i) c += u[i] * points[i];
  Mat3 sigma = -c * c.transpose();
  for (int i = 0; i < n; ++i) sigma += u[i] * points[i] * points[i].transpose();
  // (p_i - c)^T sigma^-1 (p_i - c) = M_i - 1, so scaling by the largest makes all points inside.
  const double scale = m.maxCoeff() - 1.0;
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(sigma * scale);
  EllipsoidPiece e;
  e.center = c;
  e.rotation = eig.eigenvectors();
  if (e.rotation.determinant() < 0.0) e.rotation.col(0) *= -1.0;
  e.radii = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  // Guard against hull vertices the hull computer merged away: grow to cover every point.
  double worst = 1.0;
  const Mat3 shape = e.Shape();
  for (const Vec3& p : all_points) worst = std::max(worst, (p - c).dot(shape * (p - c)));
  e.radii *= std::sqrt(worst);
  return e;
}

}  // namespace auvsim
