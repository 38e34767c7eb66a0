#include "control/mpc/mpc_controller.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "control/models/prediction_model_registry.h"
#include "control/mpc/guidance.h"
#include "control/mpc/mpc_config.h"
#include "control/mpc/mpc_nlp_impl.h"
#include "control/mpc/mpc_solver.h"
#include "control/mpc/obstacle_constraints.h"
#include "control/mpc/solve_statistics.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

class MpcController final : public Controller {
 public:
  MpcController(const World& world, MpcExtension extension);
  ControlResult Compute(const ControlRequest& request) override;
  void ReportMetrics(std::map<std::string, std::map<std::string, double>>* metrics) const override;
  std::vector<std::string> DrainLog() override {
    std::vector<std::string> out = guidance_.DrainLog();
    out.insert(out.end(), log_.begin(), log_.end());
    log_.clear();
    return out;
  }

 private:
  // The vehicle position a model state stands for (planar models keep the measured depth).
  Vec3 PositionOf(const Eigen::VectorXd& x, const VehicleState& s) const;
  // Cautious constraints: per-stage obstacle growth from the extension, else none.
  std::vector<double> ObstacleGrowth() const;
  void FillObstacles(const ControlRequest& request, MpcParameters* par,
                     std::vector<ActiveConstraint>* active);
  void AddProfile(const SolveOutcome& out);
  void AddStateSlack(const StateSlack& slack);

  const PredictionModelInfo& model_;
  MpcExtension extension_;
  ObstacleConstraints obstacles_;
  MpcConfig config_;
  Guidance guidance_;
  ModelCommand command_;
  std::vector<int> position_;  // model-state indices of x, y (, z)
  std::unique_ptr<MpcSolver> solver_;
  double max_tightening_ = 0.0;   // m, largest obstacle growth applied
  Eigen::VectorXd last_input_;    // model input applied last (u' for tracking)
  int steps_since_solution_ = 0;  // 0 = no stored plan
  std::optional<double> yaw_;     // measured yaw, unwrapped continuously across +-pi
  SolveStatistics stats_;
  double max_slack_ = 0.0;
  // Soft state rows: the largest slack applied, and how many applied plans use any.
  StateSlack max_state_slack_;
  int bound_slack_solves_ = 0, seabed_slack_solves_ = 0;
  int inexact_ = 0;  // solves stopped by max_iter/max_cpu_time at a feasible iterate
  // Profile sums over all solves (metrics group "mpc_profile", per-solve means).
  CallbackTimes callback_sum_;
  double linear_solver_sum_ms_ = 0.0;
  double linearize_sum_ms_ = 0.0, qp_sum_ms_ = 0.0;  // sqp_rti
  double wall_sum_ms_ = 0.0;
  std::vector<std::string> log_;
};

MpcController::MpcController(const World& world, MpcExtension extension)
    : model_(InfoOf(world.spec.controller.mpc.model)),
      extension_(std::move(extension)),
      obstacles_(world),
      config_(MpcConfigFromSpec(world.spec, obstacles_.layout())),
      guidance_(world, config_),
      command_(world),
      position_(model_.PositionIndices()) {
  Ipopt::SmartPtr<MpcNlpBase> nlp =
      extension_.make_nlp ? extension_.make_nlp(config_)
                          : WithNominalModel(world.spec, [&](const auto& nominal) -> MpcNlpBase* {
                              using Model = std::decay_t<decltype(nominal)>;
                              return new MpcNlp<Model>(nominal, config_);
                            });
  solver_ = std::make_unique<MpcSolver>(nlp, world.spec.controller.mpc.ipopt,
                                        world.spec.controller.mpc.solver);
  last_input_ = Eigen::VectorXd::Zero(model_.inputs());
}

Vec3 MpcController::PositionOf(const Eigen::VectorXd& x, const VehicleState& s) const {
  return Vec3(x[position_[0]], x[position_[1]],
              position_.size() > 2 ? x[position_[2]] : s.position.z());
}

std::vector<double> MpcController::ObstacleGrowth() const {
  const MpcNlpBase& nlp = solver_->nlp();
  if (!extension_.obstacle_growth || !nlp.HasSolution()) {
    return std::vector<double>(config_.horizon + 1, 0.0);
  }
  return extension_.obstacle_growth(nlp, steps_since_solution_);
}

void MpcController::FillObstacles(const ControlRequest& request, MpcParameters* par,
                                  std::vector<ActiveConstraint>* active) {
  const int p = config_.horizon;
  std::vector<double> growth;
  // Predicted vehicle positions for the trigger test: the stored plan, else the current one.
  std::vector<Vec3> plan;
  if (obstacles_.slots() > 0) {
    growth = ObstacleGrowth();
    max_tightening_ = std::max(max_tightening_, *std::max_element(growth.begin(), growth.end()));
    plan.assign(p + 1, request.measured.position);
    if (solver_->nlp().HasSolution()) {
      for (int k = 0; k <= p; ++k) {
        plan[k] =
            PositionOf(solver_->nlp().SolutionState(k + steps_since_solution_), request.measured);
      }
    }
  }
  obstacles_.Fill(request, plan, growth, p, par, active);
}

void MpcController::AddProfile(const SolveOutcome& out) {
  callback_sum_ += out.callbacks;
  linear_solver_sum_ms_ += out.linear_solver_ms;
  linearize_sum_ms_ += out.linearize_ms;
  qp_sum_ms_ += out.qp_ms;
  wall_sum_ms_ += out.wall_ms;
}

void MpcController::AddStateSlack(const StateSlack& slack) {
  // Below the interior-point solvers' tolerance a slack is a converged zero.
  constexpr double kUsed = 1e-6;
  bound_slack_solves_ += slack.bounds > kUsed;
  seabed_slack_solves_ += slack.seabed > kUsed;
  max_state_slack_.bounds = std::max(max_state_slack_.bounds, slack.bounds);
  max_state_slack_.seabed = std::max(max_state_slack_.seabed, slack.seabed);
}

ControlResult MpcController::Compute(const ControlRequest& request) {
  const VehicleState& s = request.measured;
  MpcParameters par;
  // The plant reports yaw in (-pi, pi]; the model's yaw is continuous, so unwrap it.
  yaw_ = yaw_ ? UnwrapAngle(s.euler.z(), *yaw_) : s.euler.z();
  par.x0 = ModelStateOf(model_.id, s);
  par.x0[par.x0.size() - 1] = *yaw_;
  const int nu = static_cast<int>(last_input_.size());
  // Accelerations are not what the plant reports applied: keep the model's own previous input.
  const bool accelerations = model_.input_kind == ModelInputKind::kBodyAccelerations;
  if (accelerations || request.applied.size() < nu) {
    par.u_prev = last_input_;
  } else {
    par.u_prev = request.applied.head(nu);
  }
  ControlResult result;
  guidance_.Update(request, *yaw_, &result);
  if (!result.abort_mission.empty()) {
    // Nothing to follow: stop (the least input the bounds allow) instead of driving on.
    last_input_ = Eigen::VectorXd::Zero(nu).cwiseMax(config_.input_min).cwiseMin(config_.input_max);
    result.command = command_.Command(last_input_, s);
    result.model_input = last_input_;
    return result;
  }
  par.x_ref = guidance_.ReferenceStates(request.t, s, *yaw_);
  FillObstacles(request, &par, &result.constraints);

  Eigen::VectorXd input;
  int plan_stage = 0;
  if (!par.x0.allFinite()) {
    log_.push_back("t=" + std::to_string(request.t) +
                   ": mpc: measured state is not finite, solve skipped");
    stats_.AddFailure();
    result.solve_failed = true;
    result.solve = SolveEffort{};
  } else {
    const SolveOutcome out = solver_->Solve(par, steps_since_solution_);
    const bool ok = (out.ok || out.inexact) && solver_->nlp().SolutionInput(0).allFinite();
    stats_.Add(out.wall_ms, out.iterations, ok);
    AddProfile(out);
    result.solve_failed = !ok;
    result.solve = SolveEffort{out.wall_ms, out.iterations};
    if (ok && out.inexact) {
      ++inexact_;
      log_.push_back("t=" + std::to_string(request.t) + ": mpc solve stopped (" + out.status +
                     ") at a feasible iterate; applying it");
    }
    if (ok) {
      steps_since_solution_ = 0;
      input = solver_->nlp().SolutionInput(0);
      max_slack_ = std::max(max_slack_, solver_->nlp().MaxSlack());
      AddStateSlack(solver_->nlp().MaxStateSlack());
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
      input = accelerations ? Eigen::VectorXd::Zero(nu) : par.u_prev;
      input = input.cwiseMax(config_.input_min).cwiseMin(config_.input_max);
    }
  }
  // The next solve shifts the stored plan by the steps since it was computed.
  steps_since_solution_ += 1;
  last_input_ = input;
  result.command = command_.Command(input, s);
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
  if (config_.soft_state_bounds) {
    m["max_bound_slack"] = max_state_slack_.bounds;
    m["bound_slack_solves"] = bound_slack_solves_;
  }
  if (std::isfinite(config_.seabed_max_z) && position_.size() > 2) {
    m["max_seabed_slack_m"] = max_state_slack_.seabed;
    m["seabed_slack_solves"] = seabed_slack_solves_;
  }
  if (extension_.obstacle_growth) m["tightening_max_m"] = max_tightening_;
  guidance_.ReportMetrics(metrics);
  // Where a solve's wall time goes, mean ms per solve: with Ipopt our callbacks and the linear
  // solver, with sqp_rti building the QP and solving it; rest_ms is the rest of the wall time
  // (Ipopt itself, or the SQP step's bookkeeping).
  std::map<std::string, double>& profile = (*metrics)["mpc_profile"];
  const double n = std::max(1, stats_.solves());
  profile["f_ms"] = callback_sum_.f / n;
  profile["grad_f_ms"] = callback_sum_.grad_f / n;
  profile["g_ms"] = callback_sum_.g / n;
  profile["jac_g_ms"] = callback_sum_.jac_g / n;
  profile["h_ms"] = callback_sum_.h / n;
  profile["callbacks_ms"] = callback_sum_.total() / n;
  profile["linear_solver_ms"] = linear_solver_sum_ms_ / n;
  profile["linearize_ms"] = linearize_sum_ms_ / n;
  profile["qp_ms"] = qp_sum_ms_ / n;
  profile["rest_ms"] = (wall_sum_ms_ - callback_sum_.total() - linear_solver_sum_ms_ -
                        linearize_sum_ms_ - qp_sum_ms_) /
                       n;
  profile["wall_ms"] = wall_sum_ms_ / n;
}

}  // namespace

std::unique_ptr<Controller> MakeMpcController(const World& world, MpcExtension extension) {
  return std::make_unique<MpcController>(world, std::move(extension));
}

}  // namespace auvsim
