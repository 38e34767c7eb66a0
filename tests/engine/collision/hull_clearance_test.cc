// Clearance between the hull capsule and obstacles, checked against brute force: dense samples of
// the hull axis and of the obstacle surface (with local refinement), signs from independent
// inside tests. Tolerance 2e-4 m: the refined sampling resolves distances to ~1e-5 m; the exact
// methods converge to ~1e-9 m.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>

#include "engine/collision/hull_clearance.h"
#include "engine/geometry/point_distance.h"
#include "engine/geometry/pose.h"

namespace auvsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBruteTol = 2e-4;

struct Param2 {
  double u, v;
};

// Minimum of f over [0,1]^2: a coarse grid, then the four best coarse points (so a near-tie
// between basins cannot pick the wrong one) each refined by six zoomed 21x21 grids, each 5x finer.
double MinOverSquare(const std::function<double(double, double)>& f, int coarse) {
  std::vector<std::array<double, 3>> grid;  // value, u, v
  for (int i = 0; i <= coarse; ++i)
    for (int j = 0; j <= coarse; ++j) {
      const double u = double(i) / coarse, v = double(j) / coarse;
      grid.push_back({f(u, v), u, v});
    }
  std::partial_sort(grid.begin(), grid.begin() + 4, grid.end());
  double best = kInf;
  for (int start = 0; start < 4; ++start) {
    double local = grid[start][0], bu = grid[start][1], bv = grid[start][2];
    double span = 2.0 / coarse;
    for (int level = 0; level < 6; ++level) {
      const double cu = bu, cv = bv;
      for (int i = -10; i <= 10; ++i)
        for (int j = -10; j <= 10; ++j) {
          const double u = std::clamp(cu + span * i / 10.0, 0.0, 1.0);
          const double v = std::clamp(cv + span * j / 10.0, 0.0, 1.0);
          const double val = f(u, v);
          if (val < local) local = val, bu = u, bv = v;
        }
      span /= 5.0;
    }
    best = std::min(best, local);
  }
  return best;
}

// Minimum of f over [0,1] the same way.
double MinOverSegment(const std::function<double(double)>& f) {
  constexpr int kCoarse = 100;
  double best = kInf, bt = 0;
  for (int i = 0; i <= kCoarse; ++i) {
    const double t = double(i) / kCoarse, val = f(t);
    if (val < best) best = val, bt = t;
  }
  double span = 2.0 / kCoarse;
  for (int level = 0; level < 5; ++level) {
    const double ct = bt;
    for (int i = -20; i <= 20; ++i) {
      const double t = std::clamp(ct + span * i / 20.0, 0.0, 1.0), val = f(t);
      if (val < best) best = val, bt = t;
    }
    span /= 10.0;
  }
  return best;
}

// Brute-force unsigned distance from p to a parametrised surface (several patches).
using Patch = std::function<Vec3(double, double)>;
double SurfaceDistance(const std::vector<Patch>& patches, const Vec3& p) {
  double best = kInf;
  for (const Patch& patch : patches)
    best = std::min(
        best, MinOverSquare([&](double u, double v) { return (patch(u, v) - p).norm(); }, 40));
  return best;
}

std::vector<Patch> EllipsoidPatches(const Vec3& c, const Vec3& a) {
  return {[=](double u, double v) {
    const double th = 2 * kPi * u, ph = kPi * v;
    return Vec3(c + a.cwiseProduct(Vec3(std::sin(ph) * std::cos(th), std::sin(ph) * std::sin(th),
                                        std::cos(ph))));
  }};
}

std::vector<Patch> CylinderPatches(const Vec3& c, const Eigen::Vector2d& a, double hh) {
  auto side = [=](double u, double v) {
    const double th = 2 * kPi * u;
    return Vec3(c + Vec3(a.x() * std::cos(th), a.y() * std::sin(th), -hh + 2 * hh * v));
  };
  auto cap = [=](double sign) {
    return [=](double u, double v) {
      const double th = 2 * kPi * u;
      return Vec3(c + Vec3(v * a.x() * std::cos(th), v * a.y() * std::sin(th), sign * hh));
    };
  };
  return {side, cap(1.0), cap(-1.0)};
}

WorldSpec BaseSpec() {
  WorldSpec spec;
  spec.vehicle.hull.length = 1.33;
  spec.vehicle.hull.diameter = 0.191;
  spec.vehicle.hull.center_offset = 0.1;
  return spec;
}

World MakeWorld(WorldSpec spec, std::vector<std::shared_ptr<const TriangleMesh>> meshes = {}) {
  World w;
  w.spec = std::move(spec);
  meshes.resize(w.spec.obstacles.size());
  w.meshes = std::move(meshes);
  return w;
}

VehicleState RandomVehicle(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> pos(-spread, spread), ang(-kPi, kPi), pitch(-1.2, 1.2);
  VehicleState s;
  s.position = Vec3(pos(rng), pos(rng), pos(rng));
  s.euler = Vec3(ang(rng), pitch(rng), ang(rng));
  return s;
}

// Brute-force clearance: min over the axis of (sampled signed distance) - r.
double BruteClearance(const World& w, const VehicleState& s,
                      const std::function<bool(const Vec3&)>& inside,
                      const std::vector<Patch>& patches) {
  const HullSpec& hull = w.spec.vehicle.hull;
  const double r = 0.5 * hull.diameter, half = 0.5 * hull.length - r;
  const Vec3 x = RotationFromEuler(s.euler).col(0);
  const Vec3 c = s.position + hull.center_offset * x;
  return MinOverSegment([&](double t) {
           const Vec3 p = c + (2 * t - 1) * half * x;
           const double d = SurfaceDistance(patches, p);
           return inside(p) ? -d : d;
         }) -
         r;
}

// The reported nearest points are as far apart as the clearance says.
void ExpectConsistent(const ClearanceSample& c) {
  EXPECT_NEAR((c.hull_point - c.obstacle_point).norm(), std::abs(c.clearance), 1e-6);
}

TEST(PointDistanceTest, EllipsoidMatchesSampledSurfaceIncludingAxisPlanes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> rad(0.3, 3.0), pos(-4.0, 4.0);
  for (int k = 0; k < 40; ++k) {
    const Vec3 a(rad(rng), rad(rng), rad(rng));
    Vec3 p(pos(rng), pos(rng), pos(rng));
    if (k % 4 == 1) p[k % 3] = 0.0;               // on a coordinate plane
    if (k % 4 == 2) p.setZero(), p[k % 3] = 0.3;  // on an axis, inside
    const PointDistance d = EllipsoidPointDistance(a, p);
    const double brute = SurfaceDistance(EllipsoidPatches(Vec3::Zero(), a), p);
    const bool inside = (p.array() / a.array()).square().sum() < 1.0;
    EXPECT_NEAR(d.signed_distance, inside ? -brute : brute, kBruteTol) << "case " << k;
    EXPECT_NEAR((d.nearest.array() / a.array()).square().sum(), 1.0, 1e-9);
    EXPECT_NEAR((d.nearest - p).norm(), std::abs(d.signed_distance), 1e-9);
  }
}

TEST(PointDistanceTest, SphereIsExact) {
  const PointDistance d = EllipsoidPointDistance(Vec3(2, 2, 2), Vec3(1, 2, 2));
  EXPECT_NEAR(d.signed_distance, 1.0, 1e-12);
  const PointDistance in = EllipsoidPointDistance(Vec3(2, 2, 2), Vec3(0.5, 0, 0));
  EXPECT_NEAR(in.signed_distance, -1.5, 1e-12);
}

TEST(ClearanceTest, CapsuleVsEllipsoidMatchesBruteForce) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> rad(0.4, 2.5);
  int penetrating = 0;
  for (int k = 0; k < 16; ++k) {
    WorldSpec spec = BaseSpec();
    EllipsoidSpec e;
    e.position = Vec3(0.3, -0.2, 0.5);
    e.radii = Vec3(rad(rng), rad(rng), rad(rng));
    spec.obstacles.push_back(e);
    const World w = MakeWorld(spec);
    HullClearance monitor(w);
    const VehicleState s = RandomVehicle(rng, k % 2 == 0 ? 1.0 : 3.0);
    ObstacleState st;
    st.id = 0;
    st.position = e.position;
    const ClearanceSample c = monitor.MeasureObstacle(s, st);
    const double brute = BruteClearance(
        w, s,
        [&](const Vec3& p) {
          return ((p - e.position).array() / e.radii.array()).square().sum() < 1;
        },
        EllipsoidPatches(e.position, e.radii));
    EXPECT_NEAR(c.clearance, brute, kBruteTol) << "case " << k;
    EXPECT_EQ(c.obstacle, 0);
    ExpectConsistent(c);
    penetrating += c.clearance < 0.0;
  }
  EXPECT_GT(penetrating, 2);  // the random set covers signed (overlap) cases
  EXPECT_LT(penetrating, 14);
}

TEST(ClearanceTest, CapsuleVsEllipticCylinderMatchesBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> rad(0.3, 2.5), height(0.5, 4.0);
  int penetrating = 0;
  for (int k = 0; k < 16; ++k) {
    WorldSpec spec = BaseSpec();
    CylinderSpec c;
    c.position = Vec3(-0.4, 0.2, 0.1);
    c.radii = Eigen::Vector2d(rad(rng), rad(rng));
    c.height = height(rng);
    spec.obstacles.push_back(c);
    const World w = MakeWorld(spec);
    HullClearance monitor(w);
    const VehicleState s = RandomVehicle(rng, k % 2 == 0 ? 1.0 : 3.0);
    ObstacleState st;
    st.id = 0;
    st.kind = ObstacleKind::kCylinder;
    st.position = c.position;
    const ClearanceSample got = monitor.MeasureObstacle(s, st);
    const double brute = BruteClearance(
        w, s,
        [&](const Vec3& p) {
          const Vec3 q = p - c.position;
          return (q.head<2>().array() / c.radii.array()).square().sum() < 1 &&
                 std::abs(q.z()) < 0.5 * c.height;
        },
        CylinderPatches(c.position, c.radii, 0.5 * c.height));
    EXPECT_NEAR(got.clearance, brute, kBruteTol) << "case " << k;
    ExpectConsistent(got);
    penetrating += got.clearance < 0.0;
  }
  EXPECT_GT(penetrating, 2);
  EXPECT_LT(penetrating, 14);
}

TEST(ClearanceTest, SeabedIsExactAndSigned) {
  WorldSpec spec = BaseSpec();
  spec.environment.seabed_depth = 10.0;
  const World w = MakeWorld(spec);
  HullClearance monitor(w);
  VehicleState s;
  s.position = Vec3(1, 2, 9.0);
  s.euler = Vec3(0.0, -0.5, 0.3);
  const Vec3 x = RotationFromEuler(s.euler).col(0);
  const double r = 0.0955, half = 0.665 - r;
  const Vec3 c = s.position + 0.1 * x;
  const double lowest = std::max((c + half * x).z(), (c - half * x).z()) + r;
  const ClearanceSample got = monitor.Measure(s, {});
  EXPECT_NEAR(got.clearance, 10.0 - lowest, 1e-12);
  EXPECT_EQ(got.obstacle, ClearanceSample::kSeabed);
  s.position.z() = 9.9;
  EXPECT_LT(monitor.Measure(s, {}).clearance, 0.0);
  WorldSpec open = BaseSpec();
  const ClearanceSample none = HullClearance(MakeWorld(open)).Measure(s, {}, 4.5);
  EXPECT_EQ(none.obstacle, ClearanceSample::kNothing);
  EXPECT_TRUE(std::isinf(none.clearance));
  EXPECT_EQ(none.time, 4.5);
}

// A closed box mesh with outward winding, centred at the origin.
std::shared_ptr<TriangleMesh> BoxMesh(const Vec3& h, bool inward = false) {
  auto m = std::make_shared<TriangleMesh>();
  for (int i = 0; i < 8; ++i)
    m->vertices.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(),
                             (i & 4 ? 1 : -1) * h.z());
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m->triangles.push_back({q[0], q[1], q[2]});
    m->triangles.push_back({q[0], q[2], q[3]});
  }
  if (inward)
    for (auto& t : m->triangles) std::swap(t[1], t[2]);
  return m;
}

double BoxSignedDistance(const Vec3& h, const Vec3& p) {
  const Vec3 q = p.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

TEST(ClearanceTest, CapsuleVsRotatedBoxMeshMatchesAnalyticBox) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> half(0.3, 2.0);
  int penetrating = 0;
  for (int k = 0; k < 30; ++k) {
    const Vec3 h(half(rng), half(rng), half(rng));
    WorldSpec spec = BaseSpec();
    MeshSpec m;
    m.file = "box";
    m.orientation = Vec3(0.3 * k, -0.2, 0.1 * k);
    spec.obstacles.push_back(m);
    const World w = MakeWorld(spec, {BoxMesh(h, k % 2 == 1)});  // both windings
    HullClearance monitor(w);
    const VehicleState s = RandomVehicle(rng, k % 2 == 0 ? 1.0 : 3.5);
    ObstacleState st;
    st.id = 0;
    st.kind = ObstacleKind::kMesh;
    st.position = Vec3(0.2, 0.1, -0.3);
    const Mat3 R = RotationFromEuler(m.orientation);
    const HullSpec& hull = spec.vehicle.hull;
    const Vec3 x = RotationFromEuler(s.euler).col(0);
    const Vec3 c = s.position + hull.center_offset * x;
    const double r = 0.5 * hull.diameter, ax = 0.5 * hull.length - r;
    const double brute =
        MinOverSegment([&](double t) {
          return BoxSignedDistance(h, R.transpose() * (c + (2 * t - 1) * ax * x - st.position));
        }) -
        r;
    const ClearanceSample got = monitor.MeasureObstacle(s, st);
    // Apart: FCL is exact. Overlap: axis samples every 1 cm, so within 5 mm.
    EXPECT_NEAR(got.clearance, brute, brute > 0 ? 1e-6 : 5e-3) << "case " << k;
    if (brute > 0) ExpectConsistent(got);
    penetrating += got.clearance < 0.0;
  }
  EXPECT_GT(penetrating, 5);
  EXPECT_LT(penetrating, 25);
}

TEST(ClearanceTest, HullFullyInsideClosedMeshIsNegative) {
  WorldSpec spec = BaseSpec();
  MeshSpec m;
  m.file = "big box";
  spec.obstacles.push_back(m);
  const World w = MakeWorld(spec, {BoxMesh(Vec3(5, 5, 5))});
  HullClearance monitor(w);
  VehicleState s;  // at the box centre, never touching its faces
  ObstacleState st;
  st.id = 0;
  st.kind = ObstacleKind::kMesh;
  const ClearanceSample got = monitor.MeasureObstacle(s, st);
  // The axis spans x in [-0.47, 0.67]; its deepest point is the box centre, 5 m from every face.
  // Axis samples every 1 cm: within 5 mm.
  EXPECT_NEAR(got.clearance, -5.0 - 0.0955, 5e-3);
}

TEST(ClearanceTest, OpenMeshIsASurface) {
  auto sheet = std::make_shared<TriangleMesh>();
  sheet->vertices = {Vec3(-3, -3, 0), Vec3(3, -3, 0), Vec3(3, 3, 0), Vec3(-3, 3, 0)};
  sheet->triangles = {{0, 1, 2}, {0, 2, 3}};
  WorldSpec spec = BaseSpec();
  MeshSpec m;
  m.file = "sheet";
  spec.obstacles.push_back(m);
  HullClearance monitor(MakeWorld(spec, {sheet}));
  ObstacleState st;
  st.id = 0;
  st.kind = ObstacleKind::kMesh;
  VehicleState above;
  above.position = Vec3(0, 0, -1.0);
  EXPECT_NEAR(monitor.MeasureObstacle(above, st).clearance, 1.0 - 0.0955, 1e-6);
  VehicleState below = above;
  below.position.z() = 1.0;  // either side of an open surface counts as outside
  EXPECT_NEAR(monitor.MeasureObstacle(below, st).clearance, 1.0 - 0.0955, 1e-6);
  VehicleState crossing = above;
  crossing.position.z() = 0.05;
  EXPECT_LT(monitor.MeasureObstacle(crossing, st).clearance, 0.0);
}

TEST(ClearanceTest, BroadPhaseEqualsMinimumOverAllObstacles) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> pos(-30, 30), rad(0.3, 4.0), speed(-1, 1);
  for (int scene = 0; scene < 10; ++scene) {
    WorldSpec spec = BaseSpec();
    spec.environment.seabed_depth = 25.0 + scene;
    ObstacleStates states;
    std::vector<std::shared_ptr<const TriangleMesh>> meshes;
    for (int i = 0; i < 40; ++i) {
      ObstacleState st;
      st.id = i;
      st.position = Vec3(pos(rng), pos(rng), pos(rng));
      if (i % 3 == 0) {
        EllipsoidSpec e;
        e.position = st.position;
        e.radii = Vec3(rad(rng), rad(rng), rad(rng));
        spec.obstacles.push_back(e);
        meshes.push_back(nullptr);
      } else if (i % 3 == 1) {
        CylinderSpec c;
        c.position = st.position;
        c.radii = Eigen::Vector2d(rad(rng), rad(rng));
        st.kind = ObstacleKind::kCylinder;
        spec.obstacles.push_back(c);
        meshes.push_back(nullptr);
      } else {
        MeshSpec m;
        m.file = "box";
        m.orientation = Vec3(speed(rng), speed(rng), 3 * speed(rng));
        st.kind = ObstacleKind::kMesh;
        spec.obstacles.push_back(m);
        meshes.push_back(BoxMesh(Vec3(rad(rng), rad(rng), rad(rng))));
      }
      states.push_back(st);
    }
    const World w = MakeWorld(spec, meshes);
    HullClearance monitor(w);
    for (int q = 0; q < 20; ++q) {
      const VehicleState s = RandomVehicle(rng, 25.0);
      ClearanceSample brute = monitor.MeasureSeabed(s);
      for (const ObstacleState& st : states) {
        const ClearanceSample c = monitor.MeasureObstacle(s, st);
        if (c.clearance < brute.clearance) brute = c;
      }
      const ClearanceSample got = monitor.Measure(s, states);
      EXPECT_EQ(got.clearance, brute.clearance);
      EXPECT_EQ(got.obstacle, brute.obstacle);
      // The planner's query: a lower bound, exact where the clearance is below what it needs.
      for (const double needed : {0.5, 2.0, 8.0}) {
        const double bounded = monitor.BoundedClearance(s, states, needed);
        EXPECT_LE(bounded, brute.clearance);
        if (brute.clearance < needed)
          EXPECT_EQ(bounded, brute.clearance);
        else
          EXPECT_GE(bounded, needed);
      }
    }
  }
}

// A planner running beside a quay wall (a long box mesh) with the hull along it: the bound that
// lets BoundedClearance skip the mesh is the hull's real distance there, less nothing to speak
// of, and never more than it.
TEST(ClearanceTest, BoundedClearanceBesideALongMeshIsTightAndNeverAbove) {
  WorldSpec spec = BaseSpec();
  MeshSpec m;
  m.file = "quay";
  m.orientation = Vec3(0.0, 0.0, 0.4);
  spec.obstacles.push_back(m);
  const World w = MakeWorld(spec, {BoxMesh(Vec3(20.0, 1.0, 3.0))});
  HullClearance monitor(w);
  ObstacleState st;
  st.id = 0;
  st.kind = ObstacleKind::kMesh;
  st.position = Vec3(1.0, -2.0, 4.0);
  const Mat3 R = RotationFromEuler(m.orientation);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> along(-15, 15), off(0.0, 4.0), depth(-2, 2),
      yaw(-0.3, 0.3);
  const double needed = 0.6;
  int skipped_tightly = 0;
  for (int i = 0; i < 400; ++i) {
    VehicleState s;
    // Beside the +y face, heading along the wall give or take 0.3 rad.
    s.position = st.position + R * Vec3(along(rng), 1.0 + 0.2 + off(rng), depth(rng));
    s.euler = Vec3(0.0, 0.0, m.orientation.z() + (i % 2 == 0 ? 0.0 : yaw(rng)));
    const double exact = monitor.Measure(s, {st}).clearance;
    const double bounded = monitor.BoundedClearance(s, {st}, needed);
    EXPECT_LE(bounded, exact) << "pose " << i;
    if (exact < needed) {
      EXPECT_EQ(bounded, exact) << "pose " << i;
    } else {
      EXPECT_GE(bounded, needed) << "pose " << i;
      // Parallel to the face: the box's face gap is the distance itself.
      if (i % 2 == 0) {
        EXPECT_NEAR(bounded, exact, 1e-6) << "pose " << i;
        ++skipped_tightly;
      }
    }
  }
  EXPECT_GT(skipped_tightly, 100);
}

TEST(ClearanceTest, UnknownObstacleIdIsAnError) {
  HullClearance monitor(MakeWorld(BaseSpec()));
  ObstacleState st;
  st.id = 3;
  EXPECT_THROW(monitor.Measure(VehicleState{}, {st}), std::out_of_range);
}

}  // namespace
}  // namespace auvsim
