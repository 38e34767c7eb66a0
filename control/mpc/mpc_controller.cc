#include "control/mpc/mpc_controller.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "control/depth_autopilot.h"
#include "control/gp/gp_residual_model.h"
#include "control/gp/plan_uncertainty.h"
#include "control/gp/residual_training.h"
#include "control/models/horizontal_model.h"
#include "control/models/model_3d.h"
#include "control/models/model_coefficients.h"
#include "control/models/model_state.h"
#include "control/models/tracking_inversion.h"
#include "control/models/tracking_model.h"
#include "control/mpc/mpc_nlp_impl.h"
#include "control/mpc/mpc_solver.h"
#include "control/mpc/solve_statistics.h"
#include "control/obstacles/inflation.h"
#include "control/obstacles/mesh_constraints.h"
#include "control/obstacles/selection.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

enum class ModelKind { kTracking, kHorizontal, k3d };

double Unwrap(double angle, double near) { return near + std::remainder(angle - near, 2 * M_PI); }

// A world obstacle as the controller constrains it (inflated once; the centre moves).
struct PreparedObstacle {
  bool usable = false;  // ellipsoid or cylinder (meshes are not constrained here)
  bool cylinder = false;
  bool planar = true;         // constraint on x, y only
  Vec3 radii = Vec3::Ones();  // inflated; z = vertical half extent of the inflated shape
  Vec3 static_center = Vec3::Zero();
  Vec3 motion_velocity = Vec3::Zero();
  double trigger_distance = 0.0;
};

void RequireSize(const Eigen::VectorXd& v, int n, const std::string& key) {
  if (v.size() != n) {
    throw std::runtime_error("controller.mpc." + key + ": expected " + std::to_string(n) +
                             " values for this model, got " + std::to_string(v.size()));
  }
}

// The NLP over `nominal`, or, given a residual GP (GP-MPC), over nominal + GP mean (eq. 54)
// with the residual layout training uses for this model.
template <class Model>
MpcNlpBase* NewMpcNlp(const Model& nominal, const std::shared_ptr<const ResidualGpSlot>& residual,
                      const std::string& model_name, const MpcConfig& config) {
  if (!residual) return new MpcNlp<Model>(nominal, config);
  const ResidualLayout layout = ResidualLayoutFor(model_name);
  return new MpcNlp<GpResidualModel<Model>>(
      GpResidualModel<Model>(nominal, residual, layout.gp_inputs, layout.velocity_indices), config);
}

class MpcController final : public Controller {
 public:
  MpcController(const World& world, std::shared_ptr<const ResidualGpSlot> residual);
  ControlResult Compute(const ControlRequest& request) override;
  void ReportMetrics(std::map<std::string, std::map<std::string, double>>* metrics) const override;
  std::vector<std::string> DrainLog() override {
    std::vector<std::string> out;
    out.swap(log_);
    return out;
  }

 private:
  Eigen::VectorXd ModelState(const VehicleState& s, double yaw) const;
  void FillReference(double t, const VehicleState& s, double yaw, MpcParameters* par) const;
  void FillObstacles(const ControlRequest& request, MpcParameters* par,
                     std::vector<ActiveConstraint>* active);
  // Cautious constraints: per-stage obstacle growth from the GP variance along the stored plan.
  std::vector<double> ObstacleGrowth() const;
  Eigen::VectorXd Command(const Eigen::VectorXd& input, const VehicleState& s) const;
  Vec3 PositionOf(const Eigen::VectorXd& x, const VehicleState& s) const;

  const World& world_;
  ModelKind kind_;
  MpcConfig config_;
  double period_;
  std::unique_ptr<MpcSolver> solver_;
  std::optional<TrackingInversion> inversion_;      // tracking: u' -> tau
  std::shared_ptr<const ResidualGpSlot> residual_;  // GP-MPC only
  std::optional<ResidualLayout> layout_;            // GP-MPC only
  double tightening_sigmas_ = 0.0;
  double max_tightening_ = 0.0;              // m, largest obstacle growth applied
  std::optional<DepthAutopilot> autopilot_;  // horizontal: stern planes
  ObstacleSelector selector_;
  HullCover cover_;
  std::vector<PreparedObstacle> obstacles_;
  // Mesh pieces, decomposed once; they fill the slots after the first primitive_slots_, which
  // hold ellipsoids and cylinders.
  std::optional<MeshConstraintSet> meshes_;
  int primitive_slots_ = 0;
  Eigen::VectorXd last_input_;    // model input applied last (u' for tracking)
  int steps_since_solution_ = 0;  // 0 = no stored plan
  std::optional<double> yaw_;     // measured yaw, unwrapped continuously across +-pi
  SolveStatistics stats_;
  double max_slack_ = 0.0;
  int inexact_ = 0;  // solves stopped by max_iter/max_cpu_time at a feasible iterate
  std::vector<std::string> log_;
};

MpcController::MpcController(const World& world, std::shared_ptr<const ResidualGpSlot> residual)
    : world_(world),
      period_(world.spec.controller.period),
      residual_(std::move(residual)),
      selector_(world.spec.controller.mpc.obstacle_selection) {
  const MpcSpec& mpc = world.spec.controller.mpc;
  const VehicleSpec& vehicle = world.spec.vehicle;
  const bool fully = vehicle.actuation.kind == "fully_actuated";
  if (mpc.model == "tracking_6dof") {
    kind_ = ModelKind::kTracking;
    if (!fully)
      throw std::runtime_error(
          "controller.mpc.model tracking_6dof needs vehicle.actuation.kind fully_actuated");
  } else if (mpc.model == "horizontal") {
    kind_ = ModelKind::kHorizontal;
  } else if (mpc.model == "3d") {
    kind_ = ModelKind::k3d;
  } else {
    throw std::runtime_error("controller.mpc.model: unknown model '" + mpc.model + "'");
  }
  if (kind_ != ModelKind::kTracking && fully) {
    throw std::runtime_error("controller.mpc.model " + mpc.model +
                             " needs vehicle.actuation.kind underactuated");
  }
  const MpcModelDims dims = MpcDims(mpc.model);
  const Remus100Coefficients& nominal = NominalCoefficients(world.spec);
  const Remus100Coefficients coeffs = DensityScaled(nominal, world.spec.environment.water_density);

  config_.horizon = mpc.horizon;
  config_.Q = mpc.Q;
  config_.R = mpc.R;
  config_.S = mpc.S;
  RequireSize(config_.Q, dims.states, "Q");
  RequireSize(config_.R, dims.inputs, "R");
  RequireSize(config_.S, dims.inputs, "S");
  config_.state_min =
      mpc.state_min.size() ? mpc.state_min : Eigen::VectorXd::Constant(dims.states, -kInf);
  config_.state_max =
      mpc.state_max.size() ? mpc.state_max : Eigen::VectorXd::Constant(dims.states, kInf);
  RequireSize(config_.state_min, dims.states, "state_min");
  RequireSize(config_.state_max, dims.states, "state_max");

  // Input bounds: the MPC's, intersected with the actuators' for thrust and fins.
  Eigen::VectorXd umin(dims.inputs), umax(dims.inputs);
  if (kind_ == ModelKind::kTracking) {
    RequireSize(mpc.input_min, dims.inputs, "input_min");
    RequireSize(mpc.input_max, dims.inputs, "input_max");
    umin = mpc.input_min;
    umax = mpc.input_max;
  } else {
    const ActuationSpec& a = vehicle.actuation;
    std::vector<LimitSpec> limits = {a.thrust, a.rudder};
    if (kind_ == ModelKind::k3d) limits.push_back(a.stern);
    for (int i = 0; i < dims.inputs; ++i) {
      umin[i] = limits[i].min;
      umax[i] = limits[i].max;
      if (mpc.input_min.size()) umin[i] = std::max(umin[i], mpc.input_min[i]);
      if (mpc.input_max.size()) umax[i] = std::min(umax[i], mpc.input_max[i]);
    }
    if (mpc.input_min.size()) RequireSize(mpc.input_min, dims.inputs, "input_min");
    if (mpc.input_max.size()) RequireSize(mpc.input_max, dims.inputs, "input_max");
  }
  if ((umin.array() > umax.array()).any()) {
    throw std::runtime_error("controller.mpc: input bounds (after the actuator limits) are empty");
  }
  config_.input_min = umin;
  config_.input_max = umax;
  config_.cbf_gamma = mpc.cbf_gamma;
  config_.slack_penalty = mpc.slack_penalty;

  // Obstacles: inflate once for the hull balls plus the margin.
  cover_ = CoverCapsule(vehicle.hull, mpc.hull_balls);
  const double grow = cover_.radius + mpc.safety_margin;
  for (const ObstacleSpec& spec : world.spec.obstacles) {
    PreparedObstacle o;
    if (const auto* e = std::get_if<EllipsoidSpec>(&spec)) {
      o.usable = true;
      const Eigen::VectorXd r = InflateEllipsoid(e->radii, grow);
      o.radii = Vec3(r[0], r[1], r[2]);
      o.planar = kind_ == ModelKind::kHorizontal;  // equatorial ellipse of the inflated body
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
  const int has_obstacles =
      std::any_of(obstacles_.begin(), obstacles_.end(), [](const auto& o) { return o.usable; });
  primitive_slots_ = has_obstacles ? selector_.MaxSelected() : 0;
  meshes_.emplace(world, grow);
  // Mesh pieces get their own slots: the nearest max_obstacles pieces along the predicted path.
  const int mesh_slots =
      std::min<int>(meshes_->pieces().size(), mpc.obstacle_selection.max_obstacles);
  config_.obstacle_slots = primitive_slots_ + mesh_slots;
  config_.ball_offsets = cover_.offsets;

  Ipopt::SmartPtr<MpcNlpBase> nlp;
  switch (kind_) {
    case ModelKind::kTracking:
      nlp = NewMpcNlp(TrackingModel(period_), residual_, mpc.model, config_);
      inversion_.emplace(world.spec);
      break;
    case ModelKind::kHorizontal: {
      nlp = NewMpcNlp(HorizontalModel(coeffs, period_), residual_, mpc.model, config_);
      const double depth =
          world.spec.mission.goal ? world.spec.mission.goal->position.z() : vehicle.initial.z;
      autopilot_.emplace(depth, vehicle.actuation.stern.min, vehicle.actuation.stern.max);
      break;
    }
    case ModelKind::k3d:
      nlp = NewMpcNlp(Model3d(coeffs, period_), residual_, mpc.model, config_);
      break;
  }
  solver_ = std::make_unique<MpcSolver>(nlp, mpc.ipopt);
  last_input_ = Eigen::VectorXd::Zero(dims.inputs);
  if (residual_) {
    layout_ = ResidualLayoutFor(mpc.model);
    tightening_sigmas_ = world.spec.controller.gp.tightening_sigmas;
  }
}

std::vector<double> MpcController::ObstacleGrowth() const {
  const int p = config_.horizon;
  std::vector<double> growth(p + 1, 0.0);
  const MpcNlpBase& nlp = solver_->nlp();
  if (tightening_sigmas_ <= 0.0 || !nlp.HasSolution()) return growth;
  std::vector<PlanStage> stages(p);
  for (int k = 0; k < p; ++k) {
    PlanStage& stage = stages[k];
    stage.x = nlp.SolutionState(k + steps_since_solution_);
    stage.u = nlp.SolutionInput(k + steps_since_solution_);
    stage.A = nlp.StateJacobian(stage.x, stage.u);
  }
  std::vector<int> position;
  switch (kind_) {
    case ModelKind::kTracking:
      position = {6, 7, 8};
      break;
    case ModelKind::kHorizontal:
      position = {3, 4};
      break;
    case ModelKind::k3d:
      position = {5, 6, 7};
      break;
  }
  const std::vector<double> std_m =
      PositionStdAlongPlan(stages, *residual_->model, *layout_, position);
  for (int k = 0; k <= p; ++k) growth[k] = tightening_sigmas_ * std_m[k];
  return growth;
}

Eigen::VectorXd MpcController::ModelState(const VehicleState& s, double yaw) const {
  Eigen::VectorXd x = ModelStateOf(world_.spec.controller.mpc.model, s);
  x[x.size() - 1] = yaw;  // continuous across +-pi
  return x;
}

void MpcController::FillReference(double t, const VehicleState& s, double yaw,
                                  MpcParameters* par) const {
  const int p = config_.horizon;
  const int nx = static_cast<int>(par->x0.size());
  const Reference& ref = world_.reference;
  const bool tracking = ref.active();
  par->x_ref.assign(p + 1, Eigen::VectorXd::Zero(nx));
  double heading = yaw;
  for (int k = 0; k <= p; ++k) {
    const double tk = t + k * period_;
    Vec3 pos = s.position;
    Vec3 vel = Vec3::Zero();
    double pitch = 0.0;
    if (tracking) {
      pos = ref.Position(tk);
      vel = ref.Velocity(tk);
      heading = Unwrap(ref.Heading(tk), heading);
    } else if (world_.spec.mission.goal) {
      // Line of sight from the vehicle now to the goal: heading and (3-D) pitch.
      pos = world_.spec.mission.goal->position;
      const Vec3 d = pos - s.position;
      const double horizontal = std::hypot(d.x(), d.y());
      if (horizontal > 1e-6) heading = Unwrap(std::atan2(d.y(), d.x()), yaw);
      pitch = std::atan2(-d.z(), std::max(horizontal, 1e-6));
    }
    Eigen::VectorXd& r = par->x_ref[k];
    const double speed = std::hypot(vel.x(), vel.y());
    switch (kind_) {
      case ModelKind::kTracking:
        r << speed, 0, vel.z(), 0, 0, 0, pos, 0, 0, heading;
        break;
      case ModelKind::kHorizontal:
        r << speed, 0, 0, pos.x(), pos.y(), heading;
        break;
      case ModelKind::k3d:
        pitch = std::clamp(pitch, config_.state_min[8], config_.state_max[8]);
        r << speed, 0, vel.z(), 0, 0, pos, pitch, heading;
        break;
    }
  }
}

void MpcController::FillObstacles(const ControlRequest& request, MpcParameters* par,
                                  std::vector<ActiveConstraint>* active) {
  const int p = config_.horizon;
  const int slots = config_.obstacle_slots;
  par->obstacles.assign(p + 1, std::vector<StageObstacle>(slots));
  par->slot_ids.assign(slots, -1);
  if (slots == 0) return;
  const VehicleState& s = request.measured;
  const std::vector<double> growth = ObstacleGrowth();
  max_tightening_ = std::max(max_tightening_, *std::max_element(growth.begin(), growth.end()));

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

  // Predicted vehicle positions for the trigger test: the stored plan, else the current one.
  std::vector<Vec3> plan(p + 1, s.position);
  if (solver_->nlp().HasSolution()) {
    for (int k = 0; k <= p; ++k) {
      plan[k] = PositionOf(solver_->nlp().SolutionState(k + steps_since_solution_), s);
    }
  }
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
    const PreparedObstacle& o = obstacles_[id];
    // In the horizontal model the constraint only applies within the inflated depth band.
    if (o.planar && kind_ == ModelKind::kHorizontal &&
        std::abs(s.position.z() - centers[id].z()) > o.radii.z()) {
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

  // Mesh pieces near the plan; the horizontal model (constant depth) uses planar constraints
  // within each piece's inflated depth band, like the ellipsoids.
  if (slots == primitive_slots_) return;
  const bool planar = kind_ == ModelKind::kHorizontal;
  const std::vector<PlacedMeshPiece> pieces =
      meshes_->Select(centers, plan, world_.spec.controller.mpc.obstacle_selection.range,
                      slots - primitive_slots_, planar);
  std::vector<int> mesh_trigger(obstacles_.size(), -2);  // -2: not computed yet
  for (size_t n = 0; n < pieces.size(); ++n) {
    const int j = primitive_slots_ + static_cast<int>(n);
    const MeshConstraintPiece& piece = *pieces[n].piece;
    const int id = piece.obstacle;
    if (mesh_trigger[id] == -2) mesh_trigger[id] = trigger_stage_of(id);
    // Distinct from every world obstacle id so a slot's warm start follows the same piece.
    par->slot_ids[j] = static_cast<int>(obstacles_.size()) + piece.piece;
    for (int k = 0; k <= p; ++k) {
      StageObstacle& so = par->obstacles[k][j];
      so.enabled = true;
      so.planar = planar;
      so.radii = piece.radii.array() + growth[k];
      so.center = predicted_center(id, mesh_trigger[id], k) + piece.offset;
    }
    ActiveConstraint ac;
    ac.obstacle = id;
    ac.center = pieces[n].center;
    ac.radii = piece.radii;
    active->push_back(ac);
  }
}

Vec3 MpcController::PositionOf(const Eigen::VectorXd& x, const VehicleState& s) const {
  switch (kind_) {
    case ModelKind::kTracking:
      return x.segment<3>(6);
    case ModelKind::kHorizontal:
      return Vec3(x[3], x[4], s.position.z());
    case ModelKind::k3d:
      return x.segment<3>(5);
  }
  return s.position;
}

Eigen::VectorXd MpcController::Command(const Eigen::VectorXd& input, const VehicleState& s) const {
  Eigen::VectorXd cmd;
  switch (kind_) {
    case ModelKind::kTracking:
      cmd = inversion_->Command(input.head<6>(), s);
      break;
    case ModelKind::kHorizontal:
      cmd.resize(3);
      cmd << input[0], input[1], autopilot_->SternPlane(s);
      break;
    case ModelKind::k3d:
      cmd = input;
      break;
  }
  return cmd;
}

ControlResult MpcController::Compute(const ControlRequest& request) {
  const VehicleState& s = request.measured;
  MpcParameters par;
  // The plant reports yaw in (-pi, pi]; the model's yaw is continuous, so unwrap it.
  yaw_ = yaw_ ? Unwrap(s.euler.z(), *yaw_) : s.euler.z();
  par.x0 = ModelState(s, *yaw_);
  const int nu = static_cast<int>(last_input_.size());
  if (kind_ == ModelKind::kTracking || request.applied.size() < nu) {
    par.u_prev = last_input_;
  } else {
    par.u_prev = request.applied.head(nu);
  }
  FillReference(request.t, s, *yaw_, &par);
  ControlResult result;
  FillObstacles(request, &par, &result.constraints);

  Eigen::VectorXd input;
  int plan_stage = 0;
  if (!par.x0.allFinite()) {
    log_.push_back("t=" + std::to_string(request.t) +
                   ": mpc: measured state is not finite, solve skipped");
    stats_.AddFailure();
    result.solve_failed = true;
  } else {
    const SolveOutcome out = solver_->Solve(par, steps_since_solution_);
    const bool ok = (out.ok || out.inexact) && solver_->nlp().SolutionInput(0).allFinite();
    stats_.Add(out.wall_ms, out.iterations, ok);
    result.solve_failed = !ok;
    if (ok && out.inexact) {
      ++inexact_;
      log_.push_back("t=" + std::to_string(request.t) + ": mpc solve stopped (" + out.status +
                     ") at a feasible iterate; applying it");
    }
    if (ok) {
      steps_since_solution_ = 0;
      input = solver_->nlp().SolutionInput(0);
      max_slack_ = std::max(max_slack_, solver_->nlp().MaxSlack());
    } else {
      std::ostringstream msg;
      msg << "t=" << request.t << ": mpc solve failed (" << out.status << ", " << out.iterations
          << " iterations, " << out.wall_ms << " ms)";
      if (solver_->nlp().HasSolution() && steps_since_solution_ < config_.horizon) {
        plan_stage = steps_since_solution_;  // the stored plan's stage for "now"
        msg << "; applying the previous plan at stage " << plan_stage;
      } else {
        msg << "; no usable plan, holding the previous input";
      }
      log_.push_back(msg.str());
    }
  }
  if (input.size() == 0) {
    if (plan_stage > 0) {
      input = solver_->nlp().SolutionInput(plan_stage);
      steps_since_solution_ = plan_stage;
    } else {
      solver_->nlp().ForgetSolution();
      steps_since_solution_ = 0;
      input = kind_ == ModelKind::kTracking ? Eigen::VectorXd::Zero(nu) : par.u_prev;
      input = input.cwiseMax(config_.input_min).cwiseMin(config_.input_max);
    }
  }
  // The next solve shifts the stored plan by the steps since it was computed.
  steps_since_solution_ += 1;
  last_input_ = input;
  result.command = Command(input, s);
  result.model_input = input;
  if (solver_->nlp().HasSolution()) {
    for (int k = 0; k <= config_.horizon; ++k) {
      result.predicted_positions.push_back(
          PositionOf(solver_->nlp().SolutionState(k + plan_stage), s));
    }
  }
  return result;
}

void MpcController::ReportMetrics(
    std::map<std::string, std::map<std::string, double>>* metrics) const {
  std::map<std::string, double>& m = (*metrics)["mpc"];
  m["solves"] = stats_.solves();
  m["failures"] = stats_.failures();
  m["solve_ms.median"] = stats_.Percentile(0.5);
  m["solve_ms.p95"] = stats_.Percentile(0.95);
  m["solve_ms.max"] = stats_.Max();
  m["iterations_median"] = stats_.IterationsMedian();
  m["max_slack"] = max_slack_;
  m["inexact"] = inexact_;
  if (tightening_sigmas_ > 0.0) m["tightening_max_m"] = max_tightening_;
}

}  // namespace

std::unique_ptr<Controller> MakeMpcController(const World& world) {
  return std::make_unique<MpcController>(world, nullptr);
}

std::unique_ptr<Controller> MakeMpcController(const World& world,
                                              std::shared_ptr<const ResidualGpSlot> residual) {
  return std::make_unique<MpcController>(world, std::move(residual));
}

}  // namespace auvsim
