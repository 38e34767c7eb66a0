#include "control/mpc/obstacle_constraints.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "engine/world/world.h"

namespace auvsim {
namespace {

// The rotation whose columns are `axes` (orthonormal semi-axis directions), with the last one
// negated when they form a left-handed frame: the ellipsoid is symmetric about every axis.
Eigen::Quaterniond ShellOrientation(const Mat3& axes) {
  Mat3 rotation = axes;
  if (rotation.determinant() < 0.0) rotation.col(2) = -rotation.col(2);
  return Eigen::Quaterniond(rotation).normalized();
}

}  // namespace

ObstacleConstraints::ObstacleConstraints(const World& world)
    : world_(world),
      planar_model_(InfoOf(world.spec.controller.mpc.model).planar()),
      period_(world.spec.controller.period),
      selector_(world.spec.controller.mpc.obstacle_selection) {
  const MpcSpec& mpc = world.spec.controller.mpc;
  cover_ = CoverCapsule(world.spec.vehicle.hull, mpc.hull_balls);
  const double grow = cover_.radius + mpc.safety_margin;
  for (const ObstacleSpec& spec : world.spec.obstacles) {
    Prepared o;
    if (const auto* e = std::get_if<EllipsoidSpec>(&spec)) {
      o.usable = true;
      const Eigen::VectorXd r = InflateEllipsoid(e->radii, grow);
      o.radii = Vec3(r[0], r[1], r[2]);
      o.planar = planar_model_;  // equatorial ellipse of the inflated body
      o.static_center = e->position;
      o.motion_velocity = e->motion.velocity;
      o.trigger_distance = e->motion.trigger_distance;
    } else if (const auto* c = std::get_if<CylinderSpec>(&spec)) {
      o.usable = true;
      o.cylinder = true;
      const Eigen::VectorXd r = InflateEllipsoid(c->radii, grow);
      o.radii = Vec3(r[0], r[1], 0.5 * c->height + grow);
      o.planar = true;  // the infinite cylinder contains the finite one: conservative
      o.static_center = c->position;
      o.motion_velocity = c->motion.velocity;
      o.trigger_distance = c->motion.trigger_distance;
    } else if (const auto* m = std::get_if<MeshSpec>(&spec)) {
      // Constrained piecewise (mesh_constraints.h); the pose moves like a primitive's centre.
      o.static_center = m->position;
      o.motion_velocity = m->motion.velocity;
      o.trigger_distance = m->motion.trigger_distance;
    }
    obstacles_.push_back(o);
  }
  const bool has_primitives =
      std::any_of(obstacles_.begin(), obstacles_.end(), [](const auto& o) { return o.usable; });
  primitive_slots_ = has_primitives ? selector_.MaxSelected() : 0;
  meshes_.emplace(world, grow);
  // Mesh pieces get their own slots: the nearest max_obstacles pieces along the predicted path.
  mesh_slots_ = std::min<int>(meshes_->pieces().size(), mpc.obstacle_selection.max_obstacles);
}

ObstacleLayout ObstacleConstraints::layout() const { return {slots(), cover_.offsets}; }

void ObstacleConstraints::Fill(const ControlRequest& request, const std::vector<Vec3>& plan,
                               const std::vector<double>& growth, int horizon, MpcParameters* par,
                               std::vector<ActiveConstraint>* active) {
  const int p = horizon;
  const int slots = this->slots();
  par->obstacles.assign(p + 1, std::vector<StageObstacle>(slots));
  par->slot_ids.assign(slots, -1);
  if (slots == 0) return;
  const VehicleState& s = request.measured;

  // Current centres and velocities (the run loop's obstacle states, else the static spec).
  std::vector<Vec3> centers(obstacles_.size()), velocities(obstacles_.size(), Vec3::Zero());
  std::vector<bool> may_trigger(obstacles_.size(), false);
  for (size_t i = 0; i < obstacles_.size(); ++i) centers[i] = obstacles_[i].static_center;
  if (request.obstacles) {
    for (const ObstacleState& o : *request.obstacles) {
      if (o.id < 0 || o.id >= static_cast<int>(obstacles_.size())) continue;
      centers[o.id] = o.position;
      velocities[o.id] = o.velocity;
      may_trigger[o.id] = !o.moving && !o.finished && o.motion_velocity.squaredNorm() > 0.0;
    }
  }
  std::vector<SelectionCandidate> candidates;
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    if (obstacles_[i].usable)
      candidates.push_back({static_cast<int>(i), centers[i], obstacles_[i].cylinder});
  }
  const std::vector<int> chosen = selector_.Select(s.position, s.euler.z(), candidates);

  // The stage of the plan at which a resting obstacle is triggered (-1: not within the horizon).
  auto trigger_stage_of = [&](int id) {
    if (!may_trigger[id]) return -1;
    for (int k = 0; k <= p; ++k)
      if ((plan[k] - centers[id]).norm() < obstacles_[id].trigger_distance) return k;
    return -1;
  };
  // Obstacle position at stage k: its current velocity, then its motion from the trigger on.
  auto predicted_center = [&](int id, int trigger_stage, int k) {
    Vec3 c = centers[id] + velocities[id] * (k * period_);
    if (trigger_stage >= 0 && k > trigger_stage)
      c += obstacles_[id].motion_velocity * ((k - trigger_stage) * period_);
    return c;
  };
  for (int j = 0; j < static_cast<int>(chosen.size()) && j < primitive_slots_; ++j) {
    const int id = chosen[j];
    const Prepared& o = obstacles_[id];
    // In a planar model the constraint only applies within the inflated depth band.
    if (o.planar && planar_model_ && std::abs(s.position.z() - centers[id].z()) > o.radii.z()) {
      continue;
    }
    par->slot_ids[j] = id;
    const int trigger_stage = trigger_stage_of(id);
    for (int k = 0; k <= p; ++k) {
      StageObstacle& so = par->obstacles[k][j];
      so.enabled = true;
      so.planar = o.planar;
      so.radii = o.radii.array() + growth[k];
      so.center = predicted_center(id, trigger_stage, k);
    }
    ActiveConstraint ac;
    ac.obstacle = id;
    ac.cylinder = o.cylinder;
    ac.center = centers[id];
    ac.radii = o.radii;
    active->push_back(ac);
  }

  // Mesh pieces near the plan; a planar model (constant depth) uses planar constraints within
  // each piece's inflated depth band, like the ellipsoids.
  if (mesh_slots_ == 0) return;
  const std::vector<PlacedMeshPiece> pieces =
      meshes_->Select(centers, plan, world_.spec.controller.mpc.obstacle_selection.range,
                      mesh_slots_, planar_model_);
  std::vector<int> mesh_trigger(obstacles_.size(), -2);  // -2: not computed yet
  for (size_t n = 0; n < pieces.size(); ++n) {
    const int j = primitive_slots_ + static_cast<int>(n);
    const MeshConstraintPiece& piece = *pieces[n].piece;
    const int id = piece.obstacle;
    if (mesh_trigger[id] == -2) mesh_trigger[id] = trigger_stage_of(id);
    // Distinct from every world obstacle id so a slot's warm start follows the same piece.
    par->slot_ids[j] = static_cast<int>(obstacles_.size()) + piece.piece;
    const Vec3& radii = planar_model_ ? piece.planar_radii : piece.radii;
    const Mat3& axes = planar_model_ ? piece.planar_axes : piece.axes;
    for (int k = 0; k <= p; ++k) {
      StageObstacle& so = par->obstacles[k][j];
      so.enabled = true;
      so.planar = planar_model_;
      so.radii = radii.array() + growth[k];
      so.axes = axes;
      so.center = predicted_center(id, mesh_trigger[id], k) + piece.offset;
    }
    ActiveConstraint ac;
    ac.obstacle = id;
    ac.center = pieces[n].center;
    ac.radii = radii;
    ac.orientation = ShellOrientation(axes);
    active->push_back(ac);
  }
}

}  // namespace auvsim
