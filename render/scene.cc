#include "render/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <variant>

#include "engine/geometry/pose.h"
#include "render/attitude_indicator.h"

namespace auvsim {
namespace {

constexpr Color kHullColor{0.95f, 0.78f, 0.15f, 1.0f};  // REMUS yellow
constexpr Color kFinColor{0.15f, 0.15f, 0.17f, 1.0f};
constexpr Color kObstacleColor{0.78f, 0.42f, 0.30f, 1.0f};
constexpr Color kMeshObstacleColor{0.62f, 0.60f, 0.55f, 1.0f};
constexpr Color kSeabedColor{0.72f, 0.66f, 0.50f, 1.0f};
constexpr Color kShellColor{1.0f, 0.25f, 0.2f, 0.22f};
constexpr Color kGoalColor{0.25f, 0.95f, 0.35f, 0.35f};
constexpr Color kTrailColor{0.35f, 0.95f, 1.0f, 1.0f};
constexpr Color kReferenceColor{1.0f, 1.0f, 1.0f, 1.0f};
constexpr Color kPlanColor{1.0f, 0.3f, 0.9f, 1.0f};
constexpr Color kRouteColor{1.0f, 0.72f, 0.1f, 1.0f};
constexpr Color kGaugeSafe{0.35f, 0.95f, 0.45f, 1.0f};
constexpr Color kGaugeNear{1.0f, 0.7f, 0.2f, 1.0f};
constexpr Color kGaugeUnsafe{1.0f, 0.25f, 0.2f, 1.0f};

// Propeller: three blades (fin plates narrowed to 40% chord, pitched 35 degrees) on the hub
// behind the tail cone. The spin rate is a visual cue of thrust direction, not the shaft speed
// (which at 30 fps would alias to a standstill).
constexpr int kPropellerBlades = 3;
constexpr double kPropellerChordScale = 0.4;
constexpr double kPropellerPitch = 35.0 * std::numbers::pi / 180.0;
constexpr double kPropellerTurnsPerSecond = 0.6;

// Clearance gauge in the overlay: a bar of kGaugeCells cells over [0, kGaugeFullScale] m.
constexpr int kGaugeCells = 16;
constexpr double kGaugeFullScale = 5.0;
constexpr double kGaugeNearFactor = 3.0;  // "near" below this many safety margins
constexpr Color kTextColor{1.0f, 1.0f, 1.0f, 1.0f};

// The attitude indicator right of the text block, in font units.
const Eigen::Vector2d kAttitudeCentre(150.0, 30.0);
constexpr double kAttitudeRadius = 22.0;

// The chase view's heading filter: an exponential moving average of the heading's unit vector
// with this time constant, sampled every kViewHeadingStep over kViewHeadingWindow time
// constants of the past (weights beyond are below 2 %). Fixed steps, not rows, so the cost per
// frame does not grow with the output rate.
constexpr double kViewHeadingTimeConstant = 0.8;  // s
constexpr double kViewHeadingStep = 0.05;         // s
constexpr double kViewHeadingWindow = 4.0;        // time constants

std::shared_ptr<const TriangleMesh> MakeSphere(int stacks, int slices) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = "procedural:sphere";
  for (int i = 0; i <= stacks; ++i) {
    const double polar = std::numbers::pi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double azimuth = 2.0 * std::numbers::pi * j / slices;
      mesh->vertices.emplace_back(std::sin(polar) * std::cos(azimuth),
                                  std::sin(polar) * std::sin(azimuth), std::cos(polar));
    }
  }
  const auto index = [slices](int i, int j) { return i * slices + (j % slices); };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      // Outward winding; degenerate triangles at the poles are skipped.
      if (i > 0) mesh->triangles.push_back({index(i, j), index(i + 1, j), index(i, j + 1)});
      if (i + 1 < stacks) {
        mesh->triangles.push_back({index(i, j + 1), index(i + 1, j), index(i + 1, j + 1)});
      }
    }
  }
  return mesh;
}

std::shared_ptr<const TriangleMesh> MakeCylinder(int slices) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = "procedural:cylinder";
  const auto rim = [slices](int j, double z) {
    const double a = 2.0 * std::numbers::pi * j / slices;
    return Vec3(std::cos(a), std::sin(a), z);
  };
  for (int j = 0; j < slices; ++j) {
    mesh->vertices.push_back(rim(j, -0.5));
    mesh->vertices.push_back(rim(j, 0.5));
  }
  for (int j = 0; j < slices; ++j) {
    const int a = 2 * j, b = 2 * ((j + 1) % slices);
    mesh->triangles.push_back({a, b, a + 1});
    mesh->triangles.push_back({b, b + 1, a + 1});
  }
  for (double z : {-0.5, 0.5}) {  // caps with their own vertices (sharp rim)
    const int centre = static_cast<int>(mesh->vertices.size());
    mesh->vertices.emplace_back(0, 0, z);
    for (int j = 0; j < slices; ++j) mesh->vertices.push_back(rim(j, z));
    for (int j = 0; j < slices; ++j) {
      const int a = centre + 1 + j, b = centre + 1 + (j + 1) % slices;
      if (z > 0) {
        mesh->triangles.push_back({centre, a, b});
      } else {
        mesh->triangles.push_back({centre, b, a});
      }
    }
  }
  return mesh;
}

std::shared_ptr<const TriangleMesh> MakeQuad() {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = "procedural:quad";
  mesh->vertices = {Vec3(-0.5, -0.5, 0), Vec3(0.5, -0.5, 0), Vec3(0.5, 0.5, 0), Vec3(-0.5, 0.5, 0)};
  mesh->triangles = {{0, 2, 1}, {0, 3, 2}};  // normal -z: up in NED
  return mesh;
}

Eigen::Affine3d ScaledAt(const Vec3& center, const Vec3& scale) {
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.translate(center);
  pose.scale(scale);
  return pose;
}

Eigen::Affine3d Pose(const Vec3& position, const Vec3& euler) {
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();
  pose.translate(position);
  pose.rotate(RotationFromEuler(euler));
  return pose;
}

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

}  // namespace

PrimitiveMeshes PrimitiveMeshes::Make() {
  PrimitiveMeshes p;
  p.sphere = MakeSphere(10, 18);
  p.cylinder = MakeCylinder(24);
  p.quad = MakeQuad();
  p.hull = std::make_shared<TriangleMesh>(MakeMyringHullMesh());
  p.fin = std::make_shared<TriangleMesh>(MakeFinMesh());
  p.blade = std::make_shared<TriangleMesh>(MakeFinMesh());
  return p;
}

SceneBuilder::SceneBuilder(const World& world, const RunRecord& record, SceneOptions options)
    : world_(world), record_(record), options_(options), primitives_(PrimitiveMeshes::Make()) {
  const TrajectoryRecord& trajectory = record.trajectory;
  for (const VehicleState& s : trajectory.states) bounds_.extend(s.position);
  if (trajectory.has_reference()) {
    reference_path_ = trajectory.reference;
  } else if (world.reference.active()) {
    const int samples = 400;
    for (int i = 0; i <= samples; ++i) {
      reference_path_.push_back(
          world.reference.Position(trajectory.start() + trajectory.Duration() * i / samples));
    }
  }
  for (const Vec3& p : reference_path_) bounds_.extend(p);
  if (world.spec.mission.goal) {
    const GoalSpec& goal = *world.spec.mission.goal;
    bounds_.extend(goal.position + Vec3::Constant(goal.tolerance));
    bounds_.extend(goal.position - Vec3::Constant(goal.tolerance));
  }
  // Obstacles over the whole run (their recorded positions, or the spec's when static).
  for (size_t i = 0; i < world.spec.obstacles.size(); ++i) {
    const auto extend = [&](const Vec3& center, const Vec3& half) {
      bounds_.extend(center + half);
      bounds_.extend(center - half);
    };
    const auto it = record.obstacle_tracks.find(static_cast<int>(i));
    const ObstacleSpec& obstacle = world.spec.obstacles[i];
    Vec3 half = Vec3::Zero(), spec_center = Vec3::Zero();
    if (const auto* e = std::get_if<EllipsoidSpec>(&obstacle)) {
      half = e->radii;
      spec_center = e->position;
    } else if (const auto* c = std::get_if<CylinderSpec>(&obstacle)) {
      half = Vec3(c->radii.x(), c->radii.y(), 0.5 * c->height);
      spec_center = c->position;
    } else if (const auto* m = std::get_if<MeshSpec>(&obstacle)) {
      spec_center = m->position;
      if (i < world.meshes.size() && world.meshes[i]) {
        const Mat3 rotation = RotationFromEuler(m->orientation);
        for (const Vec3& v : world.meshes[i]->vertices) {
          half = half.cwiseMax((rotation * v).cwiseAbs());
        }
      }
    }
    extend(spec_center, half);
    if (it != record.obstacle_tracks.end()) {
      for (const Vec3& c : it->second.positions) extend(c, half);
    }
  }
}

Scene SceneBuilder::Build(double time) const {
  Scene scene;
  scene.time = time;
  scene.bounds = bounds_;
  const TrajectoryRecord& trajectory = record_.trajectory;
  scene.vehicle = trajectory.StateAt(time);
  scene.view_heading = ViewHeading(time);

  AddVehicle(scene.vehicle, trajectory.InputsAt(time), &scene);
  AddObstacles(time, &scene);
  const double seabed = world_.spec.environment.seabed_depth;
  if (std::isfinite(seabed)) {
    const Vec3 center = bounds_.center();
    // Large enough that its edge lies deep in the fog.
    const double extent = std::max(400.0, 2.0 * bounds_.sizes().head<2>().maxCoeff() + 200.0);
    scene.meshes.push_back({primitives_.quad,
                            ScaledAt(Vec3(center.x(), center.y(), seabed), Vec3(extent, extent, 1)),
                            kSeabedColor, Material::kSeabed});
  }
  if (options_.trail) {
    ScenePolyline trail{{}, kTrailColor, 2.0f};
    for (int i = 0; i < trajectory.rows() && trajectory.t[i] < time; ++i) {
      trail.points.push_back(trajectory.states[i].position);
    }
    trail.points.push_back(scene.vehicle.position);
    scene.lines.push_back(std::move(trail));
  }
  if (options_.plan) {
    if (const PlanStep* step = record_.PlanAt(time); step && step->points.size() >= 2) {
      scene.lines.push_back({step->points, kPlanColor, 2.0f});
    }
  }
  AddMissionMarkers(time, &scene);
  if (options_.constraint_shells) AddConstraintShells(time, &scene);
  if (options_.overlay) AddOverlay(time, scene.vehicle, &scene);
  return scene;
}

double SceneBuilder::ViewHeading(double time) const {
  const TrajectoryRecord& trajectory = record_.trajectory;
  const int steps =
      static_cast<int>(std::ceil(kViewHeadingWindow * kViewHeadingTimeConstant / kViewHeadingStep));
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int k = 0; k <= steps; ++k) {
    const double t = time - k * kViewHeadingStep;
    if (t < trajectory.start()) break;
    const double psi = trajectory.StateAt(t).euler.z();
    sum += std::exp(-k * kViewHeadingStep / kViewHeadingTimeConstant) *
           Eigen::Vector2d(std::cos(psi), std::sin(psi));
  }
  // Before the record starts (or on a heading that averages out) the heading now.
  if (sum.norm() < 1e-9) return trajectory.StateAt(time).euler.z();
  return std::atan2(sum.y(), sum.x());
}

void SceneBuilder::AddVehicle(const VehicleState& state, const Eigen::VectorXd& inputs,
                              Scene* scene) const {
  const Eigen::Affine3d body = Pose(state.position, state.euler);
  scene->meshes.push_back({primitives_.hull, body, kHullColor, Material::kLit});
  double rudder = 0.0, stern = 0.0, thrust = 0.0;
  const std::vector<std::string>& names = record_.trajectory.input_names;
  for (size_t k = 0; k < names.size() && k < static_cast<size_t>(inputs.size()); ++k) {
    if (names[k] == "rudder") rudder = inputs[k];
    if (names[k] == "stern") stern = inputs[k];
    if (names[k] == "thrust" || names[k] == "tau_x") thrust = inputs[k];
  }
  for (FinPlacement placement : kAllFins) {
    const bool is_rudder =
        placement == FinPlacement::kUpperRudder || placement == FinPlacement::kLowerRudder;
    const Eigen::Isometry3d fin = FinPose(geometry_, placement, is_rudder ? rudder : stern);
    scene->meshes.push_back(
        {primitives_.fin, body * Eigen::Affine3d(fin.matrix()), kFinColor, Material::kLit});
  }
  const double tail_x = geometry_.cb_from_nose - geometry_.profile.Length();
  const double spin = 2.0 * std::numbers::pi * kPropellerTurnsPerSecond * scene->time *
                      (thrust > 0.0   ? 1.0
                       : thrust < 0.0 ? -1.0
                                      : 0.0);
  for (int k = 0; k < kPropellerBlades; ++k) {
    Eigen::Affine3d blade = Eigen::Affine3d::Identity();
    blade.translate(Vec3(tail_x - 0.01, 0.0, 0.0));
    blade.rotate(
        Eigen::AngleAxisd(spin + 2.0 * std::numbers::pi * k / kPropellerBlades, Vec3::UnitX()));
    blade.rotate(Eigen::AngleAxisd(kPropellerPitch, Vec3::UnitZ()));
    blade.scale(Vec3(kPropellerChordScale, 1.0, 1.0));
    scene->meshes.push_back({primitives_.blade, body * blade, kFinColor, Material::kLit});
  }
}

void SceneBuilder::AddObstacles(double time, Scene* scene) const {
  for (size_t i = 0; i < world_.spec.obstacles.size(); ++i) {
    const ObstacleSpec& obstacle = world_.spec.obstacles[i];
    const int id = static_cast<int>(i);
    if (const auto* e = std::get_if<EllipsoidSpec>(&obstacle)) {
      scene->meshes.push_back(
          {primitives_.sphere,
           ScaledAt(record_.ObstaclePositionAt(id, time, e->position), e->radii), kObstacleColor,
           Material::kLit});
    } else if (const auto* c = std::get_if<CylinderSpec>(&obstacle)) {
      scene->meshes.push_back({primitives_.cylinder,
                               ScaledAt(record_.ObstaclePositionAt(id, time, c->position),
                                        Vec3(c->radii.x(), c->radii.y(), c->height)),
                               kObstacleColor, Material::kLit});
    } else if (const auto* m = std::get_if<MeshSpec>(&obstacle)) {
      if (i >= world_.meshes.size() || !world_.meshes[i]) continue;  // not loaded: nothing to draw
      scene->meshes.push_back(
          {world_.meshes[i],
           Pose(record_.ObstaclePositionAt(id, time, m->position), m->orientation),
           kMeshObstacleColor, Material::kLit});
    }
  }
}

void SceneBuilder::AddConstraintShells(double time, Scene* scene) const {
  const ConstraintStep* step = record_.ConstraintsAt(time);
  if (!step) return;
  for (const ConstraintShell& shell : step->shells) {
    const bool cylinder = shell.shape == "cylinder";
    // The unit primitive scaled to the semi-axes in the shell's frame, then turned into NED.
    const Vec3 scale =
        cylinder ? Vec3(shell.axes.x(), shell.axes.y(), 2.0 * shell.axes.z()) : shell.axes;
    Eigen::Affine3d pose = Eigen::Affine3d::Identity();
    pose.translate(shell.center);
    pose.rotate(shell.orientation);
    pose.scale(scale);
    scene->meshes.push_back({cylinder ? primitives_.cylinder : primitives_.sphere, pose,
                             kShellColor, Material::kShell});
  }
}

void SceneBuilder::AddMissionMarkers(double time, Scene* scene) const {
  if (const PlanStep* route = record_.RouteAt(time); route && route->points.size() >= 2) {
    scene->lines.push_back({route->points, kRouteColor, 2.0f});
  }
  if (reference_path_.size() >= 2) {
    scene->lines.push_back({reference_path_, kReferenceColor, 1.5f});
    if (world_.reference.active()) {
      const Vec3 now = world_.reference.Position(time);
      scene->meshes.push_back({primitives_.sphere, ScaledAt(now, Vec3::Constant(0.15)),
                               kReferenceColor, Material::kLit});
    }
  }
  if (world_.spec.mission.goal) {
    const GoalSpec& goal = *world_.spec.mission.goal;
    scene->meshes.push_back({primitives_.sphere, ScaledAt(goal.position, Vec3::Constant(0.2)),
                             Color{kGoalColor.r, kGoalColor.g, kGoalColor.b, 1.0f},
                             Material::kLit});
    scene->meshes.push_back({primitives_.sphere,
                             ScaledAt(goal.position, Vec3::Constant(goal.tolerance)), kGoalColor,
                             Material::kShell});
  }
}

void SceneBuilder::AddOverlay(double time, const VehicleState& state, Scene* scene) const {
  const double clearance = record_.trajectory.ClearanceAt(time);
  const std::vector<std::string> lines = {
      Format("t %7.2f s", time),
      Format("speed %5.2f m/s", state.nu.head<3>().norm()),
      Format("depth %6.2f m", state.position.z()),
      std::isfinite(clearance) ? Format("clearance %6.2f m", clearance) : "clearance  -",
  };
  for (size_t i = 0; i < lines.size(); ++i) {
    scene->overlay.push_back({lines[i], 4, 4 + 11 * static_cast<int>(i), kTextColor});
  }
  if (std::isfinite(clearance)) {
    // The gauge: filled cells for the clearance left, coloured by how close the hull is to the
    // MPC's safety margin (or to contact for open loop).
    const double margin =
        world_.spec.controller.kind == "open_loop" ? 0.0 : world_.spec.controller.mpc.safety_margin;
    const int filled = std::clamp(
        static_cast<int>(std::lround(kGaugeCells * clearance / kGaugeFullScale)), 0, kGaugeCells);
    const Color tone = clearance <= margin                            ? kGaugeUnsafe
                       : clearance <= kGaugeNearFactor * margin + 0.5 ? kGaugeNear
                                                                      : kGaugeSafe;
    std::string gauge(kGaugeCells + 2, '.');
    gauge.front() = '[';
    gauge.back() = ']';
    std::fill_n(gauge.begin() + 1, filled, '#');
    scene->overlay.push_back({gauge, 4, 4 + 11 * static_cast<int>(lines.size()), tone});
  }
  AttitudeIndicator attitude = MakeAttitudeIndicator(state.euler, kAttitudeCentre, kAttitudeRadius);
  scene->overlay_lines = std::move(attitude.lines);
  scene->overlay.insert(scene->overlay.end(), attitude.labels.begin(), attitude.labels.end());
}

}  // namespace auvsim
