#include "control/gp_mpc/gp_mpc_controller.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

#include "control/gp/gp_error.h"
#include "control/gp/gp_model_io.h"
#include "control/gp_mpc/gp_residual_model.h"
#include "control/gp_mpc/plan_uncertainty.h"
#include "control/gp_mpc/residual_training.h"
#include "control/models/prediction_model_registry.h"
#include "control/mpc/mpc_controller.h"
#include "control/mpc/mpc_nlp_impl.h"
#include "engine/world/world.h"
#include "engine/world/world_path.h"

namespace auvsim {
namespace {

using Clock = std::chrono::steady_clock;

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : " ") + name;
  return out;
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// A step that ran both the GP-MPC and the nominal MPC cost both solves.
SolveEffort Sum(const std::optional<SolveEffort>& a, const std::optional<SolveEffort>& b) {
  const SolveEffort x = a.value_or(SolveEffort{}), y = b.value_or(SolveEffort{});
  return {x.wall_ms + y.wall_ms, x.iterations + y.iterations};
}

// Median wall time of one posterior-mean evaluation with Jacobian and Hessians (what one NLP
// stage costs on Jet2), over the model's training inputs.
double MedianPredictMicroseconds(const GpModel& gp) {
  const Eigen::MatrixXd& inputs = gp.data().training_inputs;
  const int samples = static_cast<int>(std::min<Eigen::Index>(inputs.rows(), 200));
  Eigen::VectorXd mean;
  Eigen::MatrixXd jacobian;
  std::vector<Eigen::MatrixXd> hessians;
  std::vector<double> micros;
  for (int i = 0; i < samples; ++i) {
    const Eigen::VectorXd z = inputs.row(i).transpose();
    const auto start = Clock::now();
    gp.PredictMeanDerivatives(z, &mean, &jacobian, &hessians);
    micros.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  return Median(std::move(micros));
}

// Cautious constraints: every obstacle grown by `sigmas` standard deviations of the predicted
// position, the GP variance propagated along the stored plan.
std::vector<double> ObstacleGrowthAlongPlan(const MpcNlpBase& nlp, int steps_since_solution,
                                            int horizon, const GpModel& gp,
                                            const ResidualLayout& layout,
                                            const std::vector<int>& position, double sigmas) {
  std::vector<PlanStage> stages(horizon);
  for (int k = 0; k < horizon; ++k) {
    PlanStage& stage = stages[k];
    stage.x = nlp.SolutionState(k + steps_since_solution);
    stage.u = nlp.SolutionInput(k + steps_since_solution);
    stage.A = nlp.StateJacobian(stage.x, stage.u);
  }
  const std::vector<double> std_m = PositionStdAlongPlan(stages, gp, layout, position);
  std::vector<double> growth(horizon + 1, 0.0);
  for (int k = 0; k <= horizon; ++k) growth[k] = sigmas * std_m[k];
  return growth;
}

class GpMpcController final : public Controller {
 public:
  GpMpcController(const World& world, ResidualGp residual)
      : world_(world),
        residual_(std::move(residual)),
        slot_(std::make_shared<ResidualGpSlot>(ResidualGpSlot{residual_.model})),
        mpc_(MakeResidualMpcController(world, slot_)),
        fallback_steps_(world.spec.controller.gp.fallback_steps),
        online_(world.spec.controller.gp.online),
        predict_us_(MedianPredictMicroseconds(*residual_.model)) {
    if (online_.window > 0) sampler_.emplace(world);
    log_.push_back(
        std::string("gp_mpc: residual GP ") +
        (residual_.loaded ? "loaded from " + world.spec.controller.gp.model : "trained in-run") +
        " (" + std::to_string(residual_.model->data().training_inputs.rows()) +
        " training points)");
  }

  ControlResult Compute(const ControlRequest& request) override {
    if (sampler_) Observe(request);
    ControlResult result;
    if (hold_ > 0) {
      --hold_;
      result = SteerNominal(request);
      result.nominal_fallback = true;
      ++nominal_steps_;
    } else {
      result = mpc_->Compute(request);
      Drain(mpc_.get());
      if (result.solve_failed) {
        // The learned model can make the problem infeasible (e.g. a residual pushing a state
        // past a bound no input can counter); the nominal MPC's solution is the safer fallback.
        ControlResult nominal = SteerNominal(request);
        const SolveEffort both = Sum(result.solve, nominal.solve);
        result.solve = both;
        nominal.solve = both;
        if (!nominal.solve_failed) {
          ++nominal_fallbacks_;
          ++nominal_steps_;
          hold_ = fallback_steps_;
          log_.push_back("t=" + std::to_string(request.t) +
                         ": gp_mpc: GP-MPC solve failed, applying the nominal MPC's solution" +
                         (hold_ > 0 ? " (and for the next " + std::to_string(hold_) + " steps)"
                                    : std::string()));
          nominal.nominal_fallback = true;
          result = std::move(nominal);
        }
      }
    }
    if (sampler_) previous_ = Previous{request.measured, result.model_input};
    return result;
  }

  void ReportMetrics(std::map<std::string, std::map<std::string, double>>* metrics) const override {
    mpc_->ReportMetrics(metrics);
    const GpModelData& data = residual_.model->data();
    std::map<std::string, double>& m = (*metrics)["gp"];
    m["training_points"] = static_cast<double>(data.training_inputs.rows());
    m["inducing_points"] = data.approximation == GpApproximation::kFitc
                               ? static_cast<double>(data.inducing_inputs.rows())
                               : static_cast<double>(data.training_inputs.rows());
    m["fit_ms"] = residual_.fit_ms;
    m["predict_us"] = predict_us_;
    m["loaded"] = residual_.loaded ? 1.0 : 0.0;
    m["nominal_fallbacks"] = nominal_fallbacks_;
    m["nominal_steps"] = nominal_steps_;
    for (std::size_t o = 0; o < data.hyperparameters.size(); ++o) {
      const SeArdHyperparameters& h = data.hyperparameters[o];
      const std::string prefix = "hyperparameters." + data.output_names[o] + ".";
      m[prefix + "sf"] = h.signal_std;
      m[prefix + "sn"] = h.noise_std;
      for (int j = 0; j < h.dimension(); ++j) {
        m[prefix + "l." + data.input_names[j]] = h.lengthscales[j];
      }
    }
    if (sampler_) {
      m["online.updates"] = static_cast<double>(update_ms_.size());
      m["online.failures"] = online_failures_;
      m["online.update_ms_median"] = Median(update_ms_);
      m["online.window_points"] = static_cast<double>(window_inputs_.size());
    }
  }

  std::vector<std::string> DrainLog() override {
    std::vector<std::string> out;
    out.swap(log_);
    return out;
  }

 private:
  // The nominal MPC's step (its log drained into this controller's).
  ControlResult SteerNominal(const ControlRequest& request) {
    if (!nominal_) nominal_ = MakeMpcController(world_);  // built at its first use
    ControlResult result = nominal_->Compute(request);
    Drain(nominal_.get());
    return result;
  }
  void Drain(Controller* controller) {
    for (std::string& line : controller->DrainLog()) log_.push_back(std::move(line));
  }

  struct Previous {
    VehicleState measured;
    Eigen::VectorXd model_input;
  };

  // Online update: the transition since the previous step joins the window; every
  // online.every steps the posterior is rebuilt on the offline data plus the window with the
  // offline hyperparameters, inducing points and scaling.
  void Observe(const ControlRequest& request) {
    if (previous_ && previous_->model_input.size() > 0) {
      Eigen::VectorXd z, d;
      sampler_->Sample(previous_->measured, previous_->model_input, request.measured, &z, &d);
      if (z.allFinite() && d.allFinite()) {
        window_inputs_.push_back(std::move(z));
        window_outputs_.push_back(std::move(d));
        if (static_cast<int>(window_inputs_.size()) > online_.window) {
          window_inputs_.pop_front();
          window_outputs_.pop_front();
        }
      }
    }
    if (++steps_ % online_.every == 0 && !window_inputs_.empty()) Rebuild(request.t);
  }

  void Rebuild(double t) {
    const auto start = Clock::now();
    GpModelData data = residual_.model->data();
    const Eigen::Index offline = data.training_inputs.rows();
    const auto extra = static_cast<Eigen::Index>(window_inputs_.size());
    data.training_inputs.conservativeResize(offline + extra, Eigen::NoChange);
    data.training_outputs.conservativeResize(offline + extra, Eigen::NoChange);
    for (Eigen::Index i = 0; i < extra; ++i) {
      data.training_inputs.row(offline + i) = window_inputs_[i].transpose();
      data.training_outputs.row(offline + i) = window_outputs_[i].transpose();
    }
    try {
      slot_->model = std::make_shared<const GpModel>(std::move(data));
      update_ms_.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    } catch (const GpError& e) {
      ++online_failures_;
      log_.push_back("t=" + std::to_string(t) +
                     ": gp_mpc: online posterior update failed, keeping the previous GP (" +
                     e.what() + ")");
    }
  }

  const World& world_;
  ResidualGp residual_;  // the offline GP
  std::shared_ptr<ResidualGpSlot> slot_;
  std::unique_ptr<Controller> mpc_;
  // Steers when a GP-MPC solve fails and for fallback_steps after. Each of the two warm-starts
  // from its own last solution, however old: a starting guess, re-simulated from the measured
  // state.
  std::unique_ptr<Controller> nominal_;
  int nominal_fallbacks_ = 0;  // failed GP-MPC solves the nominal MPC stood in for
  int nominal_steps_ = 0;      // control steps the nominal MPC steered (fallbacks and holds)
  int fallback_steps_;
  int hold_ = 0;  // steps the nominal MPC still steers
  GpOnlineSpec online_;
  double predict_us_;
  std::optional<ResidualSampler> sampler_;  // online update only
  std::optional<Previous> previous_;
  std::deque<Eigen::VectorXd> window_inputs_, window_outputs_;
  long steps_ = 0;
  std::vector<double> update_ms_;
  int online_failures_ = 0;
  std::vector<std::string> log_;
};

}  // namespace

void CheckResidualLayout(const GpModel& gp, PredictionModel mpc_model, const std::string& source) {
  const ResidualLayout layout = ResidualLayoutFor(mpc_model);
  const GpModelData& data = gp.data();
  if (data.input_names != layout.input_names || data.output_names != layout.output_names) {
    throw std::runtime_error(source + ": the GP maps (" + Joined(data.input_names) + ") -> (" +
                             Joined(data.output_names) + "), but controller.mpc.model " +
                             std::string(InfoOf(mpc_model).name) + " needs (" +
                             Joined(layout.input_names) + ") -> (" + Joined(layout.output_names) +
                             "); train it for this world with `auvsim train-gp`");
  }
}

ResidualGp ObtainResidualGp(const World& world) {
  const ControllerSpec& controller = world.spec.controller;
  ResidualGp out;
  if (!controller.gp.model.empty()) {
    std::string source = "controller.gp.model '" + controller.gp.model + "'";
    GpModel model;
    try {
      const std::filesystem::path path = ResolveWorldRelativePath(controller.gp.model, world.file);
      source = "controller.gp.model '" + path.string() + "'";
      model = LoadGpModel(path.string());
    } catch (const std::exception& e) {
      throw std::runtime_error(source + " does not load: " + e.what());
    }
    CheckResidualLayout(model, controller.mpc.model, source);
    out.model = std::make_shared<const GpModel>(std::move(model));
    out.loaded = true;
    return out;
  }
  const auto start = Clock::now();
  out.model = std::make_shared<const GpModel>(TrainResidualModel(world, controller.gp));
  out.fit_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  return out;
}

std::unique_ptr<Controller> MakeResidualMpcController(
    const World& world, std::shared_ptr<const ResidualGpSlot> residual) {
  const WorldSpec& spec = world.spec;
  const ResidualLayout layout = ResidualLayoutFor(spec.controller.mpc.model);
  MpcExtension extension;
  extension.make_nlp = [&spec, residual, layout](const MpcConfig& config) {
    return WithNominalModel(spec, [&](const auto& nominal) -> MpcNlpBase* {
      using Model = GpResidualModel<std::decay_t<decltype(nominal)>>;
      return new MpcNlp<Model>(Model(nominal, residual, layout.gp_inputs, layout.velocity_indices),
                               config);
    });
  };
  const double sigmas = spec.controller.gp.tightening_sigmas;
  if (sigmas > 0.0) {
    const int horizon = spec.controller.mpc.horizon;
    const std::vector<int> position = InfoOf(spec.controller.mpc.model).PositionIndices();
    extension.obstacle_growth = [=](const MpcNlpBase& nlp, int steps_since_solution) {
      return ObstacleGrowthAlongPlan(nlp, steps_since_solution, horizon, *residual->model, layout,
                                     position, sigmas);
    };
  }
  return MakeMpcController(world, std::move(extension));
}

std::unique_ptr<Controller> MakeGpMpcController(const World& world) {
  return std::make_unique<GpMpcController>(world, ObtainResidualGp(world));
}

}  // namespace auvsim
