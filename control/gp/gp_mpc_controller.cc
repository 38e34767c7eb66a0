#include "control/gp/gp_mpc_controller.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "control/gp/gp_error.h"
#include "control/gp/gp_model_io.h"
#include "control/gp/residual_training.h"
#include "control/mpc/mpc_controller.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

using Clock = std::chrono::steady_clock;

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : " ") + name;
  return out;
}

std::filesystem::path ResolveModelPath(const World& world, const std::string& path) {
  const std::filesystem::path given(path);
  if (given.is_relative() && !world.file.empty()) {
    const std::filesystem::path beside = world.file.parent_path() / given;
    if (std::filesystem::exists(beside)) return beside;
  }
  return given;
}

// Median wall time of one posterior-mean evaluation with Jacobian and Hessians (what one NLP
// stage costs on Jet2), over the model's training inputs.
double MedianPredictMicroseconds(const GpModel& gp) {
  const Eigen::MatrixXd& inputs = gp.data().training_inputs;
  const int samples = static_cast<int>(std::min<Eigen::Index>(inputs.rows(), 200));
  if (samples == 0) return 0.0;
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
  std::nth_element(micros.begin(), micros.begin() + samples / 2, micros.end());
  return micros[samples / 2];
}

class GpMpcController final : public Controller {
 public:
  GpMpcController(const World& world, ResidualGp residual)
      : residual_(std::move(residual)),
        mpc_(MakeMpcController(world, residual_.model)),
        predict_us_(MedianPredictMicroseconds(*residual_.model)) {
    log_.push_back(
        std::string("gp_mpc: residual GP ") +
        (residual_.loaded ? "loaded from " + world.spec.controller.gp.model : "trained in-run") +
        " (" + std::to_string(residual_.model->data().training_inputs.rows()) +
        " training points)");
  }

  ControlResult Compute(const ControlRequest& request) override { return mpc_->Compute(request); }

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
    for (std::size_t o = 0; o < data.hyperparameters.size(); ++o) {
      const SeArdHyperparameters& h = data.hyperparameters[o];
      const std::string prefix = "hyperparameters." + data.output_names[o] + ".";
      m[prefix + "sf"] = h.signal_std;
      m[prefix + "sn"] = h.noise_std;
      for (int j = 0; j < h.dimension(); ++j) {
        m[prefix + "l." + data.input_names[j]] = h.lengthscales[j];
      }
    }
  }

  std::vector<std::string> DrainLog() override {
    std::vector<std::string> out;
    out.swap(log_);
    for (std::string& line : mpc_->DrainLog()) out.push_back(std::move(line));
    return out;
  }

 private:
  ResidualGp residual_;
  std::unique_ptr<Controller> mpc_;
  double predict_us_;
  std::vector<std::string> log_;
};

}  // namespace

void CheckResidualLayout(const GpModel& gp, const std::string& mpc_model,
                         const std::string& source) {
  const ResidualLayout layout = ResidualLayoutFor(mpc_model);
  const GpModelData& data = gp.data();
  if (data.input_names != layout.input_names || data.output_names != layout.output_names) {
    throw std::runtime_error(source + ": the GP maps (" + Joined(data.input_names) + ") -> (" +
                             Joined(data.output_names) + "), but controller.mpc.model " +
                             mpc_model + " needs (" + Joined(layout.input_names) + ") -> (" +
                             Joined(layout.output_names) +
                             "); train it for this world with `auvsim train-gp`");
  }
}

ResidualGp ObtainResidualGp(const World& world) {
  const ControllerSpec& controller = world.spec.controller;
  ResidualGp out;
  if (!controller.gp.model.empty()) {
    const std::filesystem::path path = ResolveModelPath(world, controller.gp.model);
    const std::string source = "controller.gp.model '" + path.string() + "'";
    GpModel model;
    try {
      model = LoadGpModel(path.string());
    } catch (const GpError& e) {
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

std::unique_ptr<Controller> MakeGpMpcController(const World& world) {
  return std::make_unique<GpMpcController>(world, ObtainResidualGp(world));
}

}  // namespace auvsim
