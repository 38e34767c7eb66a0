#include "control/gp/gp_model.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <sstream>
#include <utility>

#include "control/gp/gp_error.h"
#include "control/gp/kmeans.h"
#include "control/gp/seeded_uniform.h"

namespace auvsim {
namespace {

using InputBuffer = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, GpModel::kMaxInputs, 1>;

// The input in the GP's standardized coordinates; throws when its size is wrong.
InputBuffer ScaledInput(const Eigen::Ref<const Eigen::VectorXd>& input,
                        const Standardizer& scaling) {
  if (input.size() != scaling.mean.size()) {
    std::ostringstream problem;
    problem << "prediction input has " << input.size() << " values, the model takes "
            << scaling.mean.size();
    throw GpError(problem.str());
  }
  return (input - scaling.mean).cwiseQuotient(scaling.scale);
}

void CheckNames(const std::vector<std::string>& names, const char* what) {
  for (const std::string& name : names) {
    const bool blank = name.empty() || std::any_of(name.begin(), name.end(), [](char c) {
                         return c == ' ' || c == '\t' || c == '\n' || c == '\r';
                       });
    if (blank) {
      throw GpError(std::string(what) + " name '" + name + "' is empty or contains whitespace");
    }
  }
}

void CheckModelData(const GpModelData& data) {
  const auto d = static_cast<Eigen::Index>(data.input_names.size());
  const auto m = static_cast<Eigen::Index>(data.output_names.size());
  const Eigen::Index n = data.training_inputs.rows();
  CheckNames(data.input_names, "input");
  CheckNames(data.output_names, "output");
  std::ostringstream problem;
  if (d == 0 || m == 0) {
    problem << "a model needs at least one input and one output";
  } else if (d > GpModel::kMaxInputs) {
    problem << "a model takes at most " << GpModel::kMaxInputs << " inputs, got " << d;
  } else if (n == 0 || data.training_inputs.cols() != d || data.training_outputs.rows() != n ||
             data.training_outputs.cols() != m) {
    problem << "training data must be n x " << d << " inputs and n x " << m << " outputs, got "
            << data.training_inputs.rows() << "x" << data.training_inputs.cols() << " and "
            << data.training_outputs.rows() << "x" << data.training_outputs.cols();
  } else if (data.input_scaling.mean.size() != d || data.input_scaling.scale.size() != d ||
             data.output_scaling.mean.size() != m || data.output_scaling.scale.size() != m) {
    problem << "normalisation sizes do not match " << d << " inputs and " << m << " outputs";
  } else if (!(data.input_scaling.scale.array() > 0.0).all() ||
             !(data.output_scaling.scale.array() > 0.0).all() ||
             !data.input_scaling.mean.allFinite() || !data.output_scaling.mean.allFinite() ||
             !data.input_scaling.scale.allFinite() || !data.output_scaling.scale.allFinite()) {
    problem << "normalisation scales must be positive and finite";
  } else if (static_cast<Eigen::Index>(data.hyperparameters.size()) != m) {
    problem << "need one hyperparameter set per output (" << m << "), got "
            << data.hyperparameters.size();
  } else if (data.approximation == GpApproximation::kFitc && data.inducing_inputs.rows() == 0) {
    problem << "a FITC model needs inducing inputs";
  }
  if (!problem.str().empty()) throw GpError(problem.str());
}

}  // namespace

GpModel::GpModel(GpModelData data) : data_(std::move(data)) {
  CheckModelData(data_);
  const Eigen::MatrixXd inputs = data_.input_scaling.Apply(data_.training_inputs);
  const Eigen::MatrixXd outputs = data_.output_scaling.Apply(data_.training_outputs);
  posteriors_.reserve(data_.output_names.size());
  for (int o = 0; o < output_dimension(); ++o) {
    const SeArdHyperparameters& hyper = data_.hyperparameters[o];
    posteriors_.push_back(data_.approximation == GpApproximation::kExact
                              ? GpPosterior::Exact(inputs, outputs.col(o), hyper, data_.jitter)
                              : GpPosterior::Fitc(inputs, outputs.col(o), data_.inducing_inputs,
                                                  hyper, data_.jitter));
  }
}

void GpModel::PredictMean(const Eigen::Ref<const Eigen::VectorXd>& input, Eigen::VectorXd* mean,
                          Eigen::MatrixXd* jacobian) const {
  const int d = input_dimension();
  const int m = output_dimension();
  const InputBuffer scaled = ScaledInput(input, data_.input_scaling);
  if (mean->size() != m) mean->resize(m);
  if (jacobian != nullptr && (jacobian->rows() != m || jacobian->cols() != d)) {
    jacobian->resize(m, d);
  }
  InputBuffer gradient(d);
  for (int o = 0; o < m; ++o) {
    const double output_scale = data_.output_scaling.scale(o);
    double value = 0.0;
    if (jacobian != nullptr) {
      value = posteriors_[o].MeanAndGradient(scaled, gradient);
      jacobian->row(o) =
          (output_scale * gradient.cwiseQuotient(data_.input_scaling.scale)).transpose();
    } else {
      value = posteriors_[o].Mean(scaled);
    }
    (*mean)(o) = data_.output_scaling.mean(o) + output_scale * value;
  }
}

void GpModel::PredictMeanDerivatives(const Eigen::Ref<const Eigen::VectorXd>& input,
                                     Eigen::VectorXd* mean, Eigen::MatrixXd* jacobian,
                                     std::vector<Eigen::MatrixXd>* hessians) const {
  const int d = input_dimension();
  const int m = output_dimension();
  const InputBuffer scaled = ScaledInput(input, data_.input_scaling);
  if (mean->size() != m) mean->resize(m);
  if (jacobian->rows() != m || jacobian->cols() != d) jacobian->resize(m, d);
  hessians->resize(m);
  InputBuffer gradient(d);
  const InputBuffer inverse_scale = data_.input_scaling.scale.cwiseInverse();
  for (int o = 0; o < m; ++o) {
    Eigen::MatrixXd& hessian = (*hessians)[o];
    if (hessian.rows() != d || hessian.cols() != d) hessian.resize(d, d);
    const double output_scale = data_.output_scaling.scale(o);
    const double value = posteriors_[o].MeanGradientHessian(scaled, gradient, hessian);
    (*mean)(o) = data_.output_scaling.mean(o) + output_scale * value;
    jacobian->row(o) = output_scale * gradient.cwiseProduct(inverse_scale).transpose();
    // Back to caller units: H_rc * scale_out / (scale_r scale_c).
    for (int c = 0; c < d; ++c) {
      for (int r = 0; r < d; ++r)
        hessian(r, c) *= output_scale * inverse_scale[r] * inverse_scale[c];
    }
  }
}

Eigen::VectorXd GpModel::PredictVariance(const Eigen::Ref<const Eigen::VectorXd>& input,
                                         bool include_noise) const {
  const Eigen::VectorXd scaled = ScaledInput(input, data_.input_scaling);
  Eigen::VectorXd variance(output_dimension());
  for (int o = 0; o < output_dimension(); ++o) {
    double v = posteriors_[o].Variance(scaled);
    if (include_noise) v += posteriors_[o].noise_variance();
    const double scale = data_.output_scaling.scale(o);
    variance(o) = scale * scale * v;
  }
  return variance;
}

GpModel TrainGpModel(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs,
                     std::vector<std::string> input_names, std::vector<std::string> output_names,
                     const GpTrainingOptions& options, GpTrainingReport* report) {
  const Eigen::Index n = inputs.rows();
  if (n < 2 || outputs.rows() != n ||
      inputs.cols() != static_cast<Eigen::Index>(input_names.size()) ||
      outputs.cols() != static_cast<Eigen::Index>(output_names.size())) {
    std::ostringstream problem;
    problem << "training needs >= 2 samples with one name per column (inputs " << n << "x"
            << inputs.cols() << " for " << input_names.size() << " names, outputs "
            << outputs.rows() << "x" << outputs.cols() << " for " << output_names.size()
            << " names)";
    throw GpError(problem.str());
  }
  if (options.inducing_points < 1 || options.max_fit_points < 2) {
    throw GpError("training needs inducing_points >= 1 and max_fit_points >= 2");
  }
  GpModelData data;
  data.input_names = std::move(input_names);
  data.output_names = std::move(output_names);
  CheckNames(data.input_names, "input");
  CheckNames(data.output_names, "output");
  data.approximation = options.approximation;
  data.input_scaling = Standardizer::Fit(inputs);
  data.output_scaling = Standardizer::Fit(outputs);
  data.training_inputs = inputs;
  data.training_outputs = outputs;
  data.jitter = options.jitter;
  const Eigen::MatrixXd scaled_inputs = data.input_scaling.Apply(inputs);
  const Eigen::MatrixXd scaled_outputs = data.output_scaling.Apply(outputs);

  // Subset of data for the likelihood: a seeded partial Fisher-Yates shuffle, kept in order.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  const int fit_points = static_cast<int>(std::min<Eigen::Index>(n, options.max_fit_points));
  std::mt19937 generator(options.seed);
  for (int i = 0; i < fit_points && fit_points < n; ++i) {
    std::swap(order[i], order[i + SeededIndex(&generator, static_cast<int>(n) - i)]);
  }
  std::sort(order.begin(), order.begin() + fit_points);
  Eigen::MatrixXd fit_inputs(fit_points, inputs.cols());
  Eigen::MatrixXd fit_outputs(fit_points, outputs.cols());
  for (int i = 0; i < fit_points; ++i) {
    fit_inputs.row(i) = scaled_inputs.row(order[i]);
    fit_outputs.row(i) = scaled_outputs.row(order[i]);
  }

  GpTrainingReport local_report;
  local_report.fit_points = fit_points;
  HyperparameterFitOptions fit = options.fit;
  fit.jitter = options.jitter;
  for (Eigen::Index o = 0; o < outputs.cols(); ++o) {
    fit.seed = options.seed + static_cast<unsigned>(o);
    local_report.fits.push_back(FitHyperparameters(fit_inputs, fit_outputs.col(o), fit));
    data.hyperparameters.push_back(local_report.fits.back().hyperparameters);
  }
  if (data.approximation == GpApproximation::kFitc) {
    data.inducing_inputs = KMeansCentres(scaled_inputs, options.inducing_points, options.seed);
    local_report.inducing_points = static_cast<int>(data.inducing_inputs.rows());
  }
  if (report != nullptr) *report = std::move(local_report);
  return GpModel(std::move(data));
}

}  // namespace auvsim
