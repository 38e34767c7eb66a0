#include "control/gp/hyperparameter_fit.h"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "control/gp/gp_error.h"
#include "control/gp/log_marginal_likelihood.h"
#include "control/gp/seeded_uniform.h"

namespace auvsim {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Minimises -log p(y|X, theta) / n; keeps the best finite point it ever evaluated so an
// Ipopt failure after progress still yields a usable fit.
class NegativeLogLikelihoodNlp : public Ipopt::TNLP {
 public:
  NegativeLogLikelihoodNlp(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                           const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                           const Eigen::VectorXd& start, const JitterOptions& jitter)
      : x_(x), y_(y), lower_(lower), upper_(upper), start_(start), jitter_(jitter) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = static_cast<Index>(start_.size());
    m = 0;
    nnz_jac_g = 0;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number*, Number*) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = lower_(i);
      x_u[i] = upper_(i);
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    for (Index i = 0; i < n; ++i) x[i] = start_(i);
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    // Line-search trial points need only the value (one Cholesky), not the O(n^3) gradient.
    const Eigen::Map<const Eigen::VectorXd> theta(x, n);
    if (!Evaluate(theta, false)) return false;
    obj_value = value_;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    const Eigen::Map<const Eigen::VectorXd> theta(x, n);
    if (!Evaluate(theta, true)) return false;
    for (Index i = 0; i < n; ++i) grad_f[i] = gradient_(i);
    return true;
  }
  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override {
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {}

  bool found_finite() const { return best_value_ < std::numeric_limits<double>::infinity(); }
  const Eigen::VectorXd& best_theta() const { return best_theta_; }
  double best_log_likelihood() const { return -best_value_ * static_cast<double>(y_.size()); }
  int evaluations() const { return evaluations_; }

 private:
  bool Evaluate(const Eigen::VectorXd& theta, bool with_gradient) {
    const bool cached = evaluated_ && theta == theta_;
    if (cached && (!with_gradient || has_gradient_)) return valid_;
    theta_ = theta;
    evaluated_ = true;
    valid_ = false;
    has_gradient_ = false;
    ++evaluations_;
    try {
      const double scale = 1.0 / static_cast<double>(y_.size());
      Eigen::VectorXd gradient;
      const double lml = LogMarginalLikelihood(x_, y_, SeArdHyperparameters::FromLog(theta_),
                                               with_gradient ? &gradient : nullptr, jitter_);
      if (!std::isfinite(lml) || (with_gradient && !gradient.allFinite())) return false;
      value_ = -lml * scale;
      if (with_gradient) gradient_ = -gradient * scale;
    } catch (const GpError&) {
      return false;  // Ipopt backtracks from a point where K is numerically indefinite
    }
    valid_ = true;
    has_gradient_ = with_gradient;
    if (value_ < best_value_) {
      best_value_ = value_;
      best_theta_ = theta_;
    }
    return true;
  }

  const Eigen::MatrixXd& x_;
  const Eigen::VectorXd& y_;
  Eigen::VectorXd lower_, upper_, start_;
  JitterOptions jitter_;
  Eigen::VectorXd theta_, gradient_, best_theta_;
  double value_ = 0.0;
  double best_value_ = std::numeric_limits<double>::infinity();
  bool evaluated_ = false;
  bool valid_ = false;
  bool has_gradient_ = false;
  int evaluations_ = 0;
};

double StandardDeviation(const Eigen::VectorXd& v) {
  return std::sqrt((v.array() - v.mean()).square().mean());
}

}  // namespace

HyperparameterFitResult FitHyperparameters(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                           const HyperparameterFitOptions& options) {
  const Eigen::Index d = x.cols();
  if (x.rows() < 2 || x.rows() != y.size() || d == 0 || !x.allFinite() || !y.allFinite()) {
    std::ostringstream problem;
    problem << "hyperparameter fit needs >= 2 finite points with one output each (got " << x.rows()
            << "x" << d << " inputs, " << y.size() << " outputs)";
    throw GpError(problem.str());
  }
  if (options.restarts < 1) throw GpError("hyperparameter fit needs at least one start");
  const HyperparameterBounds& b = options.bounds;
  Eigen::VectorXd lower(d + 2), upper(d + 2);
  lower << std::log(b.min_signal_std), Eigen::VectorXd::Constant(d, std::log(b.min_lengthscale)),
      std::log(b.min_noise_std);
  upper << std::log(b.max_signal_std), Eigen::VectorXd::Constant(d, std::log(b.max_lengthscale)),
      std::log(b.max_noise_std);
  if (!(lower.array() < upper.array()).all()) {
    throw GpError("hyperparameter bounds must have min < max for every parameter");
  }

  SeArdHyperparameters heuristic;
  heuristic.lengthscales.resize(d);
  for (Eigen::Index j = 0; j < d; ++j) {
    const double spread = StandardDeviation(x.col(j));
    heuristic.lengthscales(j) = spread > 0.0 ? spread : 1.0;
  }
  const double output_spread = StandardDeviation(y);
  heuristic.signal_std = output_spread > 0.0 ? output_spread : 1.0;
  heuristic.noise_std = 0.1 * heuristic.signal_std;
  const Eigen::VectorXd centre = heuristic.ToLog();

  std::mt19937 generator(options.seed);
  const double spread_log = std::log(10.0);  // random starts within a decade of the heuristic
  HyperparameterFitResult result;
  result.log_marginal_likelihood = -std::numeric_limits<double>::infinity();
  for (int start = 0; start < options.restarts; ++start) {
    Eigen::VectorXd theta = centre;
    if (start > 0) {
      for (Eigen::Index i = 0; i < theta.size(); ++i) {
        theta(i) += spread_log * (2.0 * SeededUniform(&generator) - 1.0);
      }
    }
    theta = theta.cwiseMax(lower).cwiseMin(upper);

    Ipopt::SmartPtr<NegativeLogLikelihoodNlp> nlp =
        new NegativeLogLikelihoodNlp(x, y, lower, upper, theta, options.jitter);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->Options()->SetIntegerValue("print_level", 0);
    app->Options()->SetStringValue("sb", "yes");
    app->Options()->SetStringValue("hessian_approximation", "limited-memory");
    app->Options()->SetIntegerValue("max_iter", options.max_iterations);
    app->Options()->SetNumericValue("tol", options.tolerance);
    app->Options()->SetNumericValue("acceptable_tol", 100.0 * options.tolerance);
    app->Options()->SetIntegerValue("acceptable_iter", 5);
    // "" = no options file: a stray ipopt.opt in the working directory must not change fits.
    if (app->Initialize("") != Ipopt::Solve_Succeeded) {
      throw GpError("Ipopt failed to initialise for the hyperparameter fit");
    }
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
    if (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) {
      ++result.starts_succeeded;
    } else {
      ++result.starts_failed;
    }
    result.evaluations += nlp->evaluations();
    if (nlp->found_finite() && nlp->best_log_likelihood() > result.log_marginal_likelihood) {
      result.log_marginal_likelihood = nlp->best_log_likelihood();
      result.hyperparameters = SeArdHyperparameters::FromLog(nlp->best_theta());
    }
  }
  if (!std::isfinite(result.log_marginal_likelihood)) {
    std::ostringstream problem;
    problem << "hyperparameter fit found no point with a finite likelihood in " << options.restarts
            << " starts (" << x.rows() << " points)";
    throw GpError(problem.str());
  }
  return result;
}

}  // namespace auvsim
