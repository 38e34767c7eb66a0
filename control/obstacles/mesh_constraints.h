#pragma once
// Mesh obstacles as the MPC's oriented ellipsoid constraints.
//
// Each mesh is decomposed once (DecomposeMesh) into oriented pieces (MVEEs); mesh motion is a
// pure translation, so each piece is turned once into NED relative to the mesh position and
// grown by the hull-ball radius plus the margin in its own axes (InflateEllipsoid, a sound
// Minkowski bound, rotation invariant). The planar (constant-depth) constraint is the shadow of
// the inflated piece on the horizontal plane, an ellipse turned about z that contains its cross
// section at every depth. Per control step only a translation and a selection remain.

#include <vector>

#include "control/obstacles/mesh_ellipsoids.h"
#include "engine/world/world.h"

namespace auvsim {

// One inflated, oriented constraint ellipsoid of a mesh obstacle.
struct MeshConstraintPiece {
  int obstacle = 0;                     // index in WorldSpec::obstacles
  int piece = 0;                        // unique over all meshes of the world (for warm starts)
  Vec3 offset = Vec3::Zero();           // centre relative to the mesh position (NED)
  Mat3 axes = Mat3::Identity();         // semi-axis directions (NED) as columns
  Vec3 radii = Vec3::Ones();            // inflated semi-axes along `axes`
  Mat3 planar_axes = Mat3::Identity();  // the shadow's semi-axis directions (a turn about z)
  Vec3 planar_radii = Vec3::Ones();     // the shadow's semi-axes; z: the vertical half extent

  // Normalized level (sum of squares, <= 1 inside) of the inflated piece centred at `center`.
  double Level(const Vec3& center, const Vec3& p) const {
    return (axes.transpose() * (p - center)).cwiseQuotient(radii).squaredNorm();
  }
};

// A selected piece at the mesh's current position.
struct PlacedMeshPiece {
  const MeshConstraintPiece* piece = nullptr;
  Vec3 center = Vec3::Zero();
};

class MeshConstraintSet {
 public:
  // Decomposes every mesh obstacle of `world` (world.meshes, already scaled). `grow` is the
  // hull-ball radius plus the safety margin (m, >= 0).
  MeshConstraintSet(const World& world, double grow, const MeshDecompositionOptions& options = {});

  bool empty() const { return pieces_.empty(); }
  const std::vector<MeshConstraintPiece>& pieces() const { return pieces_; }

  // The pieces whose inflated ellipsoid may come within `range` of `path` (a lower bound of the
  // distance: PiecesNearPath's bounding-sphere gap, tightened by the level-set gap), nearest first,
  // at most `max_pieces`. `mesh_positions[i]` is the current position of world obstacle i (only
  // mesh entries are read). With `depth_band`, only pieces whose inflated vertical extent
  // (planar_radii.z()) contains path[0].z() (for the constant-depth horizontal model, whose
  // constraint is planar).
  std::vector<PlacedMeshPiece> Select(const std::vector<Vec3>& mesh_positions,
                                      const std::vector<Vec3>& path, double range, int max_pieces,
                                      bool depth_band) const;

 private:
  std::vector<MeshConstraintPiece> pieces_;
  std::vector<std::vector<int>> by_obstacle_;  // per world obstacle: indices into pieces_
};

}  // namespace auvsim
