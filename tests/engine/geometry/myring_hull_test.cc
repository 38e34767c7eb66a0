#include "engine/geometry/myring_hull.h"

#include <gtest/gtest.h>

namespace auvsim {
namespace {

// Signed volume by the divergence theorem: positive only for a closed, outward-wound mesh.
double SignedVolume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (const auto& t : mesh.triangles) {
    volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
  }
  return volume;
}

TEST(MyringHull, ProfileMatchesPrestero) {
  const MyringProfile profile;
  EXPECT_NEAR(profile.Length(), 1.3327, 1e-4);
  EXPECT_DOUBLE_EQ(profile.Radius(0.5), 0.0955);
  EXPECT_NEAR(profile.Radius(profile.NoseLength()), 0.0955, 1e-12);  // nose meets midbody
  EXPECT_GT(profile.Radius(0.0), 0.0);                               // truncated nose
  EXPECT_GT(profile.Radius(profile.Length()), 0.0);                  // propeller hub
  EXPECT_LT(profile.Radius(profile.Length()), 0.03);
  EXPECT_EQ(profile.Radius(-0.1), 0.0);
}

TEST(MyringHull, MeshVolumeMatchesTheProfile) {
  // Prestero/X report 0.03165 m^3; an 18-gon ring inscribes the circle, so the mesh volume is
  // smaller by the polygon area ratio (sin(2pi/18) * 18 / (2pi) = 0.980) up to profile sampling.
  const TriangleMesh hull = MakeMyringHullMesh();
  const double volume = SignedVolume(hull);
  EXPECT_NEAR(volume, 0.03165 * 0.980, 0.0004);
  // CB at 0.611 m aft of the nose: the nose tip is at body x = +0.611.
  double max_x = -1, min_x = 1;
  for (const Vec3& v : hull.vertices) {
    max_x = std::max(max_x, v.x());
    min_x = std::min(min_x, v.x());
  }
  EXPECT_NEAR(max_x, 0.611, 1e-9);
  EXPECT_NEAR(min_x, 0.611 - 1.3327, 1e-4);
}

TEST(MyringHull, FinsHaveTheirPlanformAndDeflectWithPresteroSigns) {
  const Remus100Geometry geometry;
  const TriangleMesh fin = MakeFinMesh(geometry.fin);
  EXPECT_NEAR(SignedVolume(fin), geometry.fin.area * geometry.fin.thickness, 1e-12);
  const Vec3 trailing_edge(-0.75 * geometry.fin.Chord(), 0, 0.5 * geometry.fin.span);
  // +rudder: trailing edges to port (-y), both rudders.
  for (FinPlacement p : {FinPlacement::kUpperRudder, FinPlacement::kLowerRudder}) {
    EXPECT_LT((FinPose(geometry, p, 0.2) * trailing_edge).y(), -0.01);
    EXPECT_NEAR((FinPose(geometry, p, 0.0) * trailing_edge).y(), 0.0, 1e-12);
  }
  // +stern: trailing edges down (+z).
  for (FinPlacement p : {FinPlacement::kPortStern, FinPlacement::kStarboardStern}) {
    EXPECT_GT((FinPose(geometry, p, 0.2) * trailing_edge).z(), 0.01);
  }
  // The post sits at x_fin from the CB; the upper rudder points up (-z), port plane to -y.
  const Vec3 post_tip(0, 0, geometry.fin.span);
  EXPECT_NEAR((FinPose(geometry, FinPlacement::kUpperRudder, 0.0) * post_tip).x(), -0.638, 1e-12);
  EXPECT_LT((FinPose(geometry, FinPlacement::kUpperRudder, 0.0) * post_tip).z(), -0.1);
  EXPECT_LT((FinPose(geometry, FinPlacement::kPortStern, 0.0) * post_tip).y(), -0.1);
}

TEST(MyringHull, WholeVehicleMergesHullAndFourFins) {
  const TriangleMesh hull = MakeMyringHullMesh();
  const TriangleMesh fin = MakeFinMesh();
  const TriangleMesh vehicle = MakeRemus100Mesh(0.1, -0.1);
  EXPECT_EQ(vehicle.triangles.size(), hull.triangles.size() + 4 * fin.triangles.size());
  EXPECT_LT(vehicle.triangles.size(), 2000u);  // low-poly budget for llvmpipe
  for (const auto& t : vehicle.triangles) {
    for (int k : t) ASSERT_LT(k, static_cast<int>(vehicle.vertices.size()));
  }
}

}  // namespace
}  // namespace auvsim
