// Mesh -> ellipsoid decomposition: every vertex inside its piece's ellipsoid (level <= 1 + 1e-9),
// conservatism threshold met where the split budget allows, and path-local selection.

#include <gtest/gtest.h>

#include <cmath>

#include "control/obstacles/mesh_ellipsoids.h"

namespace auvsim {
namespace {

// Closed box mesh [lo, hi] with `n` subdivisions per edge (so it can be split finely).
void AddBox(TriangleMesh* m, const Vec3& lo, const Vec3& hi) {
  const int base = static_cast<int>(m->vertices.size());
  for (int i = 0; i < 8; ++i)
    m->vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                             i & 4 ? hi.z() : lo.z());
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m->triangles.push_back({base + q[0], base + q[1], base + q[2]});
    m->triangles.push_back({base + q[0], base + q[2], base + q[3]});
  }
}

// An L made of 20 unit cubes along x then 20 along y: strongly non-convex.
TriangleMesh LShape() {
  TriangleMesh m{.source = "L", .vertices = {}, .triangles = {}};
  for (int i = 0; i < 20; ++i) AddBox(&m, Vec3(i, 0, 0), Vec3(i + 1, 1, 1));
  for (int j = 1; j < 20; ++j) AddBox(&m, Vec3(0, j, 0), Vec3(1, j + 1, 1));
  return m;
}

void ExpectEveryTriangleEnclosed(const TriangleMesh& m, const MeshEllipsoids& e) {
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const int piece = e.triangle_piece[t];
    ASSERT_GE(piece, 0);
    for (int v : m.triangles[t]) EXPECT_LE(e.pieces[piece].Level(m.vertices[v]), 1.0 + 1e-9);
  }
}

TEST(MeshEllipsoidsTest, NonConvexMeshIsSplitUntilTight) {
  const TriangleMesh m = LShape();
  MeshDecompositionOptions no_split;
  no_split.max_conservatism = 1e9;
  no_split.max_overhang = 1e9;
  const MeshEllipsoids one = DecomposeMesh(m, no_split);
  ASSERT_EQ(one.pieces.size(), 1u);
  const MeshEllipsoids split = DecomposeMesh(m);
  ExpectEveryTriangleEnclosed(m, split);
  EXPECT_GE(split.pieces.size(), 2u);  // each straight arm alone is box-like (2.72)
  double total = 0.0;
  for (const auto& p : split.pieces) total += p.Volume();
  // The single MVEE of the L blocks far more water than the pieces together.
  EXPECT_LT(total, 0.25 * one.pieces[0].Volume());
  for (double c : split.conservatism) EXPECT_LE(c, 3.0);
}

TEST(MeshEllipsoidsTest, FlatTerrainPatchIsEnclosed) {
  TriangleMesh m;
  m.source = "flat";
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) m.vertices.emplace_back(i, j, 0.0);
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const int a = i * 11 + j;
      m.triangles.push_back({a, a + 11, a + 1});
      m.triangles.push_back({a + 1, a + 11, a + 12});
    }
  const MeshEllipsoids e = DecomposeMesh(m);
  ExpectEveryTriangleEnclosed(m, e);
}

TEST(MeshEllipsoidsTest, PiecesNearPathKeepsOnlyNearbyOnes) {
  const TriangleMesh m = LShape();
  const MeshEllipsoids e = DecomposeMesh(m);
  const Mat3 r = Mat3::Identity();
  const Vec3 pos(100, 0, 0);
  const std::vector<Vec3> path{Vec3(100 + 25, 0.5, 0.5), Vec3(100 + 22, 0.5, 0.5)};
  const auto near = PiecesNearPath(e.pieces, r, pos, path, 3.0, 8);
  ASSERT_FALSE(near.empty());
  EXPECT_LT(near.size(), e.pieces.size());
  for (const auto& p : near) EXPECT_GT(p.center.x(), 100 + 10);  // the far arm of the L
  EXPECT_TRUE(PiecesNearPath(e.pieces, r, pos, {Vec3(0, 0, 0)}, 3.0, 8).empty());
  EXPECT_LE(PiecesNearPath(e.pieces, r, pos, path, 1e3, 2).size(), 2u);
}

TEST(MeshEllipsoidsTest, EmptyMeshIsRejected) {
  TriangleMesh m;
  m.source = "empty.obj";
  EXPECT_THROW(DecomposeMesh(m), std::invalid_argument);
}

}  // namespace
}  // namespace auvsim
