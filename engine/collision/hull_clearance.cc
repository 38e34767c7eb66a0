#include "engine/collision/hull_clearance.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

#include <Eigen/Geometry>

#include "engine/geometry/point_distance.h"
#include "engine/geometry/pose.h"

namespace auvsim {
namespace {

// Golden-section iterations on the hull axis: the bracket shrinks to 0.618^48 ~ 1e-10 of the
// axis length, far below any distance tolerance used downstream.
constexpr int kGoldenIterations = 48;
// Spacing of axis samples when a mesh overlaps the hull (the only case FCL cannot resolve):
// sd is 1-Lipschitz, so the reported penetration is within half this of the exact value.
constexpr double kMeshSampleSpacing = 0.01;
// Given up by the mesh bounding box's face-gap bound (LowerBound), against GJK's 1e-10 m.
constexpr double kGapSlack = 1e-9;

struct Segment {
  Vec3 a, b;  // axis end points (centres of the hemispherical caps)
  Vec3 At(double t) const { return a + t * (b - a); }
};

// Euclidean distance from p to the segment [a, b] (2-D or 3-D).
template <class V>
double SegmentPointDistance(const V& a, const V& b, const V& p) {
  const V d = b - a;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// Minimum of a convex function of t in [0, 1] (golden-section search plus both end points).
template <class F>
std::pair<double, double> MinimizeConvex(const F& f) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0.0, hi = 1.0;
  double t1 = hi - g * (hi - lo), t2 = lo + g * (hi - lo);
  double f1 = f(t1), f2 = f(t2);
  for (int i = 0; i < kGoldenIterations; ++i) {
    if (f1 <= f2) {
      hi = t2;
      t2 = t1;
      f2 = f1;
      t1 = hi - g * (hi - lo);
      f1 = f(t1);
    } else {
      lo = t1;
      t1 = t2;
      f1 = f2;
      t2 = lo + g * (hi - lo);
      f2 = f(t2);
    }
  }
  std::pair<double, double> best = f1 <= f2 ? std::make_pair(t1, f1) : std::make_pair(t2, f2);
  for (double t : {0.0, 1.0}) {
    const double v = f(t);
    if (v < best.second) best = {t, v};
  }
  return best;
}

// Fills the sample from the axis point `s`, its nearest obstacle surface point `q`, the signed
// distance of `s` and an outward surface normal at `q` (used when s lies on the surface).
ClearanceSample MakeSample(const Vec3& s, const Vec3& q, double sd, const Vec3& normal_at_q,
                           double radius, int obstacle) {
  Vec3 outward = s - q;
  const double n = outward.norm();
  outward = n > 1e-12 ? Vec3(outward / n * (sd < 0.0 ? -1.0 : 1.0)) : normal_at_q;
  ClearanceSample out;
  out.clearance = sd - radius;
  out.obstacle = obstacle;
  out.obstacle_point = q;
  out.hull_point = s - radius * outward;
  return out;
}

// A closed mesh in its own frame with FCL's BVH and the angle-weighted pseudo-normals of
// Baerentzen & Aanaes (2005), which give inside/outside from the nearest feature.
struct MeshGeometry {
  std::shared_ptr<const TriangleMesh> mesh;
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;
  bool closed = false;       // closed, consistently oriented, non-zero volume
  double orientation = 1.0;  // -1 when the triangles wind inward
  std::vector<Vec3> face_normals;
  std::vector<Vec3> vertex_normals;
  std::map<std::pair<int, int>, Vec3> edge_normals;  // key (min, max) vertex index
};

std::shared_ptr<MeshGeometry> BuildMeshGeometry(std::shared_ptr<const TriangleMesh> mesh) {
  auto geo = std::make_shared<MeshGeometry>();
  geo->mesh = mesh;
  geo->bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh->triangles.size());
  for (const auto& t : mesh->triangles) tris.emplace_back(t[0], t[1], t[2]);
  geo->bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(mesh->vertices.size()));
  geo->bvh->addSubModel(mesh->vertices, tris);
  geo->bvh->endModel();

  // Closed and consistently oriented: every directed edge once, its reverse exactly once.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh->triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  bool closed = true;
  for (const auto& [edge, count] : directed) {
    auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) {
      closed = false;
      break;
    }
  }
  double volume6 = 0.0;
  const auto& v = mesh->vertices;
  for (const auto& t : mesh->triangles) volume6 += v[t[0]].dot(v[t[1]].cross(v[t[2]]));
  double extent = 0.0;
  for (const auto& p : v) extent = std::max(extent, p.cwiseAbs().maxCoeff());
  geo->closed = closed && std::abs(volume6) > 1e-12 * std::pow(std::max(extent, 1e-9), 3);
  geo->orientation = volume6 < 0.0 ? -1.0 : 1.0;
  if (!geo->closed) return geo;

  geo->face_normals.resize(mesh->triangles.size());
  geo->vertex_normals.assign(v.size(), Vec3::Zero());
  for (size_t f = 0; f < mesh->triangles.size(); ++f) {
    const auto& t = mesh->triangles[f];
    Vec3 n = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    const double len = n.norm();
    n = len > 0.0 ? Vec3(n / len * geo->orientation) : Vec3::Zero();
    geo->face_normals[f] = n;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e1 = v[t[(k + 1) % 3]] - v[t[k]], e2 = v[t[(k + 2) % 3]] - v[t[k]];
      const double denom = e1.norm() * e2.norm();
      if (denom > 0.0) {
        const double angle = std::acos(std::clamp(e1.dot(e2) / denom, -1.0, 1.0));
        geo->vertex_normals[t[k]] += angle * n;
      }
      const int a = t[k], b = t[(k + 1) % 3];
      // Vec3 default-constructs uninitialised, so insert zero explicitly.
      geo->edge_normals.try_emplace({std::min(a, b), std::max(a, b)}, Vec3::Zero()).first->second +=
          n;
    }
  }
  return geo;
}

// Closest point on triangle (a, b, c) to p (Ericson, Real-Time Collision Detection 5.1.5), with
// the feature it lies on: 0..2 vertex a/b/c, 3 edge ab, 4 edge bc, 5 edge ca, 6 face.
Vec3 ClosestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int* feature) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return *feature = 0, a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return *feature = 1, b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return *feature = 3, Vec3(a + d1 / (d1 - d3) * ab);
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return *feature = 2, c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return *feature = 5, Vec3(a + d2 / (d2 - d6) * ac);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return *feature = 4, Vec3(b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b));
  const double denom = 1.0 / (va + vb + vc);
  *feature = 6;
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct MeshPointQuery {
  double signed_distance;  // negative inside (closed meshes only)
  Vec3 nearest;
  Vec3 normal;  // outward pseudo-normal at `nearest` (closed) or face normal (open)
};

// Exact distance from p (mesh frame) to the mesh surface: FCL's sphere-triangle distance is
// closed-form, so the triangle it reports is truly nearest; the sign comes from the pseudo-normal
// of the nearest feature of that triangle.
MeshPointQuery QueryMeshPoint(const MeshGeometry& geo, const Vec3& p) {
  static const auto probe = std::make_shared<fcl::Sphered>(1e-9);
  fcl::DistanceRequestd request(true);
  fcl::DistanceResultd result;
  fcl::distance(geo.bvh.get(), fcl::Transform3d::Identity(), probe.get(),
                fcl::Transform3d(Eigen::Translation3d(p)), request, result);
  const auto& tri = geo.mesh->triangles.at(static_cast<size_t>(result.b1));
  const auto& v = geo.mesh->vertices;
  int feature = 6;
  const Vec3 q = ClosestOnTriangle(p, v[tri[0]], v[tri[1]], v[tri[2]], &feature);
  MeshPointQuery out{(p - q).norm(), q, Vec3::Zero()};
  const Vec3 face = (v[tri[1]] - v[tri[0]]).cross(v[tri[2]] - v[tri[0]]).normalized();
  if (!geo.closed) {
    out.normal = face;
    return out;
  }
  if (feature < 3) {
    out.normal = geo.vertex_normals[tri[feature]];
  } else if (feature < 6) {
    const int a = tri[feature - 3], b = tri[(feature - 2) % 3];
    out.normal = geo.edge_normals.at({std::min(a, b), std::max(a, b)});
  } else {
    out.normal = face * geo.orientation;
  }
  if ((p - q).dot(out.normal) < 0.0) out.signed_distance = -out.signed_distance;
  out.normal.normalize();
  return out;
}

struct EllipsoidObstacle {
  Vec3 radii;
};
struct CylinderObstacle {
  Eigen::Vector2d radii;
  double half_height;
};
struct MeshObstacle {
  Mat3 rotation;  // mesh frame -> NED
  Vec3 bound_center_local;
  Vec3 bound_half_extents;  // the mesh-frame bounding box around bound_center_local
  std::shared_ptr<MeshGeometry> geometry;
};

struct Obstacle {
  std::variant<EllipsoidObstacle, CylinderObstacle, MeshObstacle> shape;
  double bound_radius = 0.0;  // sphere around the obstacle's bound centre enclosing it
};

}  // namespace

struct HullClearance::Impl {
  double radius = 0.0;         // hull radius
  double axis_half = 0.0;      // half length of the axis segment
  double center_offset = 0.0;  // hull centre ahead of the CB
  double hull_half_length = 0.0;
  double seabed = kInf;
  std::vector<Obstacle> obstacles;

  Segment HullAxis(const VehicleState& s, Vec3* center) const {
    const Vec3 x_axis = RotationFromEuler(s.euler).col(0);
    *center = s.position + center_offset * x_axis;
    return {*center - axis_half * x_axis, *center + axis_half * x_axis};
  }

  const Obstacle& At(int id) const {
    if (id < 0 || id >= static_cast<int>(obstacles.size()))
      throw std::out_of_range("HullClearance: obstacle id " + std::to_string(id) +
                              " is not in the world");
    return obstacles[static_cast<size_t>(id)];
  }

  Vec3 BoundCenter(const Obstacle& o, const ObstacleState& state) const {
    if (const auto* m = std::get_if<MeshObstacle>(&o.shape))
      return state.position + m->rotation * m->bound_center_local;
    return state.position;
  }

  ClearanceSample Convex(const Segment& axis, const Obstacle& o, const ObstacleState& st) const {
    const auto sd = [&](const Vec3& p) -> PointDistance {
      const Vec3 local = p - st.position;
      if (const auto* e = std::get_if<EllipsoidObstacle>(&o.shape))
        return EllipsoidPointDistance(e->radii, local);
      const auto& c = std::get<CylinderObstacle>(o.shape);
      return EllipticCylinderPointDistance(c.radii, c.half_height, local);
    };
    const auto [t, value] =
        MinimizeConvex([&](double t) { return sd(axis.At(t)).signed_distance; });
    const Vec3 s = axis.At(t);
    const PointDistance pd = sd(s);
    const Vec3 q = pd.nearest + st.position;
    Vec3 normal;
    if (const auto* e = std::get_if<EllipsoidObstacle>(&o.shape)) {
      normal = pd.nearest.cwiseQuotient(e->radii.cwiseProduct(e->radii)).normalized();
    } else {
      const auto& c = std::get<CylinderObstacle>(o.shape);
      const bool on_cap = std::abs(std::abs(pd.nearest.z()) - c.half_height) < 1e-12;
      normal = on_cap ? Vec3(0, 0, std::copysign(1.0, pd.nearest.z()))
                      : Vec3(pd.nearest.x() / (c.radii.x() * c.radii.x()),
                             pd.nearest.y() / (c.radii.y() * c.radii.y()), 0.0)
                            .normalized();
    }
    (void)value;
    return MakeSample(s, q, pd.signed_distance, normal, radius, st.id);
  }

  ClearanceSample Mesh(const Segment& axis, const MeshObstacle& m, const ObstacleState& st) const {
    const MeshGeometry& geo = *m.geometry;
    // Work in the mesh frame so FCL's mesh transform is the identity.
    const Vec3 a = m.rotation.transpose() * (axis.a - st.position);
    const Vec3 b = m.rotation.transpose() * (axis.b - st.position);
    const Vec3 centre = 0.5 * (a + b);
    const Vec3 dir = b - a;
    const double length = dir.norm();
    const Eigen::Quaterniond rot = Eigen::Quaterniond::FromTwoVectors(
        Vec3::UnitZ(), length > 0.0 ? Vec3(dir / length) : Vec3::UnitZ());
    fcl::Transform3d capsule_pose = fcl::Transform3d::Identity();
    capsule_pose.linear() = rot.toRotationMatrix();
    capsule_pose.translation() = centre;
    fcl::Capsuled capsule(radius, length);
    fcl::DistanceRequestd request(true);
    request.gjk_solver_type = fcl::GST_INDEP;
    request.distance_tolerance = 1e-10;  // GJK stop threshold (default 1e-6 m)
    fcl::DistanceResultd result;
    fcl::distance(geo.bvh.get(), fcl::Transform3d::Identity(), &capsule, capsule_pose, request,
                  result);

    MeshPointQuery best{kInf, Vec3::Zero(), Vec3::Zero()};
    Vec3 best_s = centre;
    if (result.min_distance > 0.0) {
      // Apart from the surface: the axis point nearest the mesh decides inside/outside for the
      // whole hull (it cannot change without crossing the surface).
      const Vec3 p_mesh = result.nearest_points[0], p_hull = result.nearest_points[1];
      const Vec3 u = (p_mesh - p_hull).normalized();
      best_s = p_hull - radius * u;
      best = QueryMeshPoint(geo, best_s);
    }
    if (result.min_distance <= 0.0 || best.signed_distance < 0.0) {
      // Overlap: minimise sd along the axis by samples (sd is not convex for general meshes).
      const int n = std::max(2, static_cast<int>(std::ceil(length / kMeshSampleSpacing)) + 1);
      best.signed_distance = kInf;
      for (int i = 0; i < n; ++i) {
        const Vec3 s = a + (static_cast<double>(i) / (n - 1)) * dir;
        const MeshPointQuery q = QueryMeshPoint(geo, s);
        if (q.signed_distance < best.signed_distance) {
          best = q;
          best_s = s;
        }
      }
    }
    ClearanceSample out =
        MakeSample(best_s, best.nearest, best.signed_distance, best.normal, radius, st.id);
    // FCL found contact: samples may straddle the touching point; the hull overlaps regardless.
    if (result.min_distance <= 0.0) out.clearance = std::min(out.clearance, 0.0);
    out.obstacle_point = st.position + m.rotation * out.obstacle_point;
    out.hull_point = st.position + m.rotation * out.hull_point;
    return out;
  }

  ClearanceSample One(const Segment& axis, const ObstacleState& st) const {
    const Obstacle& o = At(st.id);
    if (const auto* m = std::get_if<MeshObstacle>(&o.shape)) return Mesh(axis, *m, st);
    return Convex(axis, o, st);
  }

  // Lower bound on One(axis, st).clearance, from an enclosing shape whose distance to the hull
  // axis is closed-form (the broad phase of Nearest).
  double LowerBound(const Segment& axis, const ObstacleState& st) const {
    const Obstacle& o = At(st.id);
    if (const auto* c = std::get_if<CylinderObstacle>(&o.shape)) {
      const Eigen::Vector2d a = axis.a.head<2>(), b = axis.b.head<2>();
      return SegmentPointDistance(a, b, Eigen::Vector2d(st.position.head<2>())) -
             c->radii.maxCoeff() - radius;
    }
    // Ellipsoids and meshes: the bounding sphere (an ellipsoid's is its largest semi-axis).
    const double sphere =
        SegmentPointDistance(axis.a, axis.b, BoundCenter(o, st)) - o.bound_radius - radius;
    const auto* m = std::get_if<MeshObstacle>(&o.shape);
    if (m == nullptr) return sphere;
    // A long or flat mesh (a quay wall, terrain) sits far inside its sphere: its bounding box
    // bounds tighter. Every axis point is within half the axis' length of its midpoint, so the
    // box's distance to the midpoint less that half bounds the axis' distance to it from below.
    const Vec3 a = m->rotation.transpose() * (axis.a - st.position) - m->bound_center_local;
    const Vec3 b = m->rotation.transpose() * (axis.b - st.position) - m->bound_center_local;
    const Vec3 mid = 0.5 * (a + b);
    const double box = (mid.cwiseAbs() - m->bound_half_extents).cwiseMax(0.0).norm();
    // And along each box axis the axis' extent and the box's are at least their gap apart, so
    // the gaps' norm bounds the distance too: tight beside a face the axis runs along, hence
    // less kGapSlack (FCL's distance is good to its GJK tolerance).
    const Vec3 gaps = (a.cwiseMin(b) - m->bound_half_extents)
                          .cwiseMax(-m->bound_half_extents - a.cwiseMax(b))
                          .cwiseMax(0.0);
    return std::max(
        {sphere, box - 0.5 * (b - a).norm() - radius, gaps.norm() - radius - kGapSlack});
  }

  // The broad phase of Measure and BoundedClearance: the seabed, then the obstacles by
  // increasing LowerBound, the rest skipped once a bound reaches min(best exact, needed). Returns
  // the best exact sample found; *lower (if given) gets min(its clearance, the first bound
  // skipped): a lower bound on the clearance that equals it when below `needed`.
  ClearanceSample Nearest(const Segment& axis, const ObstacleStates& obstacles, double needed,
                          double* lower) const {
    ClearanceSample best = Seabed(axis);
    std::vector<std::pair<double, const ObstacleState*>> candidates;
    candidates.reserve(obstacles.size());
    for (const ObstacleState& st : obstacles) {
      const double bound = LowerBound(axis, st);
      if (bound < best.clearance) candidates.emplace_back(bound, &st);
    }
    std::sort(candidates.begin(), candidates.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    double skipped = kInf;
    for (const auto& [bound, st] : candidates) {
      if (bound >= std::min(best.clearance, needed)) {
        skipped = bound;
        break;
      }
      ClearanceSample c = One(axis, *st);
      if (c.clearance < best.clearance) best = c;
    }
    if (lower != nullptr) *lower = std::min(best.clearance, skipped);
    return best;
  }

  ClearanceSample Seabed(const Segment& axis) const {
    ClearanceSample out;
    if (!std::isfinite(seabed)) return out;
    const Vec3 s = axis.a.z() > axis.b.z()   ? axis.a
                   : axis.b.z() > axis.a.z() ? axis.b
                                             : Vec3(0.5 * (axis.a + axis.b));
    out.clearance = seabed - s.z() - radius;
    out.obstacle = ClearanceSample::kSeabed;
    out.hull_point = s + radius * Vec3::UnitZ();
    out.obstacle_point = Vec3(s.x(), s.y(), seabed);
    return out;
  }
};

HullClearance::HullClearance(const World& world) : impl_(std::make_unique<Impl>()) {
  const HullSpec& hull = world.spec.vehicle.hull;
  impl_->radius = 0.5 * hull.diameter;
  impl_->axis_half = std::max(0.0, 0.5 * hull.length - impl_->radius);
  impl_->center_offset = hull.center_offset;
  impl_->hull_half_length = std::max(0.5 * hull.length, impl_->radius);
  impl_->seabed = world.spec.environment.seabed_depth;
  for (size_t i = 0; i < world.spec.obstacles.size(); ++i) {
    const ObstacleSpec& spec = world.spec.obstacles[i];
    Obstacle& o = impl_->obstacles.emplace_back();
    if (const auto* e = std::get_if<EllipsoidSpec>(&spec)) {
      o.shape = EllipsoidObstacle{e->radii};
      o.bound_radius = e->radii.maxCoeff();
    } else if (const auto* c = std::get_if<CylinderSpec>(&spec)) {
      o.shape = CylinderObstacle{c->radii, 0.5 * c->height};
      o.bound_radius = std::hypot(c->radii.maxCoeff(), 0.5 * c->height);
    } else {
      const auto& m = std::get<MeshSpec>(spec);
      const std::shared_ptr<const TriangleMesh> mesh =
          i < world.meshes.size() ? world.meshes[i] : nullptr;
      if (!mesh || mesh->triangles.empty())
        throw std::invalid_argument("HullClearance: mesh obstacle " + std::to_string(i) + " (" +
                                    m.file + ") has no loaded mesh");
      Vec3 lo = mesh->vertices.front(), hi = lo;
      for (const Vec3& v : mesh->vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      MeshObstacle mo{RotationFromEuler(m.orientation), 0.5 * (lo + hi), 0.5 * (hi - lo),
                      BuildMeshGeometry(mesh)};
      for (const Vec3& v : mesh->vertices)
        o.bound_radius = std::max(o.bound_radius, (v - mo.bound_center_local).norm());
      o.shape = std::move(mo);
    }
  }
}

HullClearance::~HullClearance() = default;
HullClearance::HullClearance(HullClearance&&) noexcept = default;
HullClearance& HullClearance::operator=(HullClearance&&) noexcept = default;

ClearanceSample HullClearance::Measure(const VehicleState& s, const ObstacleStates& obstacles,
                                       double time) const {
  Vec3 center;
  ClearanceSample best = impl_->Nearest(impl_->HullAxis(s, &center), obstacles, kInf, nullptr);
  best.time = time;
  return best;
}

double HullClearance::BoundedClearance(const VehicleState& s, const ObstacleStates& obstacles,
                                       double needed) const {
  Vec3 center;
  double lower = kInf;
  impl_->Nearest(impl_->HullAxis(s, &center), obstacles, needed, &lower);
  return lower;
}

ClearanceSample HullClearance::MeasureObstacle(const VehicleState& s,
                                               const ObstacleState& obstacle) const {
  Vec3 center;
  return impl_->One(impl_->HullAxis(s, &center), obstacle);
}

ClearanceSample HullClearance::MeasureSeabed(const VehicleState& s) const {
  Vec3 center;
  return impl_->Seabed(impl_->HullAxis(s, &center));
}

double HullClearance::HullReach() const {
  return std::abs(impl_->center_offset) + impl_->hull_half_length;
}

double HullClearance::AxisReach() const {
  return std::abs(impl_->center_offset) + impl_->axis_half;
}

}  // namespace auvsim
