#pragma once
// A multi-output GP regression model: one independent SE-ARD GP per output, sharing the inputs
// (chosen by the caller, e.g. body velocities and actuator inputs). Inputs and outputs are
// standardised inside; callers see their own units. This is what the GP-MPC evaluates.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/gp/gp_posterior.h"
#include "control/gp/hyperparameter_fit.h"
#include "control/gp/robust_cholesky.h"
#include "control/gp/se_ard_kernel.h"
#include "control/gp/standardizer.h"

namespace auvsim {

enum class GpApproximation {
  kExact,  // all training points; O(n^3) to build, O(n d) per mean
  kFitc,   // M inducing points; O(n M^2) to build, O(M d) per mean
};

// Everything a model is made of; the posteriors are rebuilt from it (training and loading use
// the same path, so a loaded model predicts bit-identically).
struct GpModelData {
  std::vector<std::string> input_names;  // no whitespace (the file format is token based)
  std::vector<std::string> output_names;
  GpApproximation approximation = GpApproximation::kExact;
  Standardizer input_scaling;
  Standardizer output_scaling;
  std::vector<SeArdHyperparameters> hyperparameters;  // one per output, standardised units
  Eigen::MatrixXd training_inputs;                    // n x d, caller units
  Eigen::MatrixXd training_outputs;                   // n x m, caller units
  Eigen::MatrixXd inducing_inputs;                    // M x d, standardised units; empty for kExact
  JitterOptions jitter;
};

class GpModel {
 public:
  static constexpr int kMaxInputs = 64;  // predictions use fixed-capacity stack buffers

  GpModel() = default;
  // Validates `data` (sizes, names, finiteness) and builds one posterior per output.
  // Throws GpError.
  explicit GpModel(GpModelData data);

  bool empty() const { return posteriors_.empty(); }
  int input_dimension() const { return static_cast<int>(data_.input_names.size()); }
  int output_dimension() const { return static_cast<int>(data_.output_names.size()); }
  const GpModelData& data() const { return data_; }
  const GpPosterior& posterior(int output) const { return posteriors_.at(output); }

  // Posterior means (size m) and, if `jacobian` is given, d mean / d input (m x d), in caller
  // units. No allocation when `mean` / `jacobian` already have the right size.
  void PredictMean(const Eigen::Ref<const Eigen::VectorXd>& input, Eigen::VectorXd* mean,
                   Eigen::MatrixXd* jacobian = nullptr) const;
  // Means, Jacobian and one Hessian (d x d) per output, in caller units.
  void PredictMeanDerivatives(const Eigen::Ref<const Eigen::VectorXd>& input, Eigen::VectorXd* mean,
                              Eigen::MatrixXd* jacobian,
                              std::vector<Eigen::MatrixXd>* hessians) const;
  // Posterior variances (size m) in caller units; with `include_noise` the variance of a new
  // observation (eq. 53), without it that of the latent function (what the MPC propagates).
  Eigen::VectorXd PredictVariance(const Eigen::Ref<const Eigen::VectorXd>& input,
                                  bool include_noise) const;

 private:
  GpModelData data_;
  std::vector<GpPosterior> posteriors_;
};

struct GpTrainingOptions {
  // kFitc with min(inducing_points, n) inducing points placed by k-means on the standardised
  // inputs; kExact uses every training point.
  GpApproximation approximation = GpApproximation::kFitc;
  int inducing_points = 100;
  // Hyperparameters are fitted on the exact likelihood of a seeded random subset of at most
  // this many points (subset of data), since the exact fit is O(n^3) per evaluation.
  int max_fit_points = 400;
  unsigned seed = 1;  // subset, k-means and random starts
  HyperparameterFitOptions fit;
  JitterOptions jitter;
};

struct GpTrainingReport {
  std::vector<HyperparameterFitResult> fits;  // one per output
  int fit_points = 0;
  int inducing_points = 0;
};

// `inputs` n x d, `outputs` n x m (one row per sample). Throws GpError on bad data.
GpModel TrainGpModel(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs,
                     std::vector<std::string> input_names, std::vector<std::string> output_names,
                     const GpTrainingOptions& options, GpTrainingReport* report = nullptr);

}  // namespace auvsim
