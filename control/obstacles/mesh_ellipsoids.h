#pragma once
// Mesh obstacle -> a few enclosing ellipsoids for the MPC's smooth constraints, computed once at
// load in the mesh frame.
//
// One MVEE of a large or non-convex mesh (wreck, pipeline, terrain) would block far more water
// than the mesh does, so the triangles are split recursively at the median of their centroids
// along the principal axis of the piece, until each piece's conservatism (ellipsoid volume /
// volume of the convex hull of the piece) is at most `max_conservatism`. 3 is chosen because
// the MVEE of a box is already 2.72 times its volume: rounder or box-like pieces stop, elongated
// bent or branched ones keep splitting. The ratio alone accepts one ellipsoid for a wide flat
// patch (terrain) that then bulges far above it, so a piece is also split while its ellipsoid
// reaches more than `max_overhang` beyond the piece's extent along any of its axes (the water
// the MPC would be kept out of needlessly). Every vertex of every triangle lies in the ellipsoid of
// its piece, so the union covers the mesh surface (the clearance monitor stays the ground truth
// for contact).

#include <vector>

#include "control/obstacles/mvee.h"
#include "engine/geometry/triangle_mesh.h"

namespace auvsim {

struct MeshDecompositionOptions {
  double max_conservatism = 3.0;
  double max_overhang = 1.5;  // m
  int max_pieces = 32;
  int min_triangles = 4;  // never split a piece below this many triangles
  MveeOptions mvee;
};

struct MeshEllipsoids {
  std::vector<EllipsoidPiece> pieces;  // mesh frame
  std::vector<double> conservatism;    // per piece: ellipsoid volume / piece hull volume
  std::vector<double> overhang;        // per piece: m beyond the piece's extent (max over axes)
  std::vector<int> triangle_piece;     // per triangle: the piece that encloses it
};

// Throws std::invalid_argument for a mesh without triangles.
MeshEllipsoids DecomposeMesh(const TriangleMesh& mesh,
                             const MeshDecompositionOptions& options = {});

// Pieces moved to NED by the obstacle pose (x_ned = rotation * x_mesh + position).
EllipsoidPiece TransformPiece(const EllipsoidPiece& piece, const Mat3& rotation,
                              const Vec3& position);

// The NED pieces that could come within `range` of any point of `path` (bounding-sphere test:
// |p - c| - max radius < range), nearest first, at most `max_pieces`. Keeps the Ipopt
// constraint set small.
std::vector<EllipsoidPiece> PiecesNearPath(const std::vector<EllipsoidPiece>& mesh_pieces,
                                           const Mat3& rotation, const Vec3& position,
                                           const std::vector<Vec3>& path, double range,
                                           int max_pieces);

}  // namespace auvsim
