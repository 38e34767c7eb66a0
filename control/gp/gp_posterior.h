#pragma once
// A trained single-output GP, ready to predict, in the (standardised) coordinates it was built
// in. Exact GP and FITC share one form, so the MPC-facing code does not care which it is:
//   mean(x)     = sum_i w_i k(x, z_i)                         (eq. 52, zero prior mean)
//   var_f(x)    = sf^2 - |L1^-1 k(x)|^2 + |L2^-1 L1^-1 k(x)|^2  (eq. 53 without sn^2)
// Exact: z = training inputs, L1 L1^T = K + sn^2 I, no L2.
// FITC (Snelson & Ghahramani 2006): z = inducing inputs, L1 L1^T = Kuu, L2 L2^T = I + V D^-1 V^T
// with V = L1^-1 Kuf and D = diag(Kff - V^T V) + sn^2.
// Mean + gradient cost O(M d) with no allocation; the variance costs O(M^2).

#include <Eigen/Core>

#include "control/gp/robust_cholesky.h"
#include "control/gp/se_ard_kernel.h"

namespace auvsim {

class GpPosterior {
 public:
  // `x` has one input per row. Throw GpError on bad sizes, bad hyperparameters or a kernel
  // matrix that stays indefinite with the allowed jitter.
  static GpPosterior Exact(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                           const SeArdHyperparameters& hyper, const JitterOptions& jitter = {});
  static GpPosterior Fitc(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                          const Eigen::MatrixXd& inducing, const SeArdHyperparameters& hyper,
                          const JitterOptions& jitter = {});

  double Mean(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  // Returns the mean and writes d mean / d x into `gradient` (size d).
  double MeanAndGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                         Eigen::Ref<Eigen::VectorXd> gradient) const;
  // Also writes the Hessian d^2 mean / dx^2 (d x d), O(M d^2): for exact-Hessian NLPs.
  double MeanGradientHessian(const Eigen::Ref<const Eigen::VectorXd>& x,
                             Eigen::Ref<Eigen::VectorXd> gradient,
                             Eigen::Ref<Eigen::MatrixXd> hessian) const;
  // Variance of the latent function; add noise_variance() for a new observation.
  double Variance(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  double noise_variance() const { return hyper_.noise_std * hyper_.noise_std; }
  const SeArdHyperparameters& hyperparameters() const { return hyper_; }
  int basis_size() const { return static_cast<int>(weights_.size()); }
  int input_dimension() const { return hyper_.dimension(); }
  double jitter() const { return jitter_; }  // absolute jitter the factorisations needed

 private:
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  GpPosterior(const SeArdHyperparameters& hyper, const Eigen::MatrixXd& basis);
  Eigen::VectorXd KernelVector(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  // What the mean's derivatives are made of, with M basis points z_i: writes the kernel terms
  // t_i = w_i exp(-1/2 (x - z_i)^T Lambda^-1 (x - z_i)) into `terms` (size M) and the rows
  // a_i = Lambda^-1 (x - z_i) into `differences` (M x d), and returns sum_i t_i (summed in order,
  // as Mean() does). Then mean = sf^2 sum t_i, gradient = -sf^2 A^T t and
  // Hessian = sf^2 (A^T diag(t) A - sum(t) Lambda^-1), Lambda = diag(l^2).
  double DerivativeFactors(const Eigen::Ref<const Eigen::VectorXd>& x,
                           Eigen::Ref<Eigen::MatrixXd> differences,
                           Eigen::Ref<Eigen::VectorXd> terms) const;
  // Writes x / l into `scaled_x` (size d) and t_i = w_i exp(-1/2 |x/l - z_i/l|^2) into `terms`
  // (size M): the one evaluation of the kernel the means and their derivatives share, so they
  // agree bit for bit.
  void KernelTerms(const Eigen::Ref<const Eigen::VectorXd>& x, double* scaled_x,
                   double* terms) const;

  SeArdHyperparameters hyper_;
  double signal_variance_ = 1.0;
  Eigen::VectorXd inverse_lengthscales_;
  RowMajorMatrix scaled_basis_;    // z_i / l, one basis point per row
  RowMajorMatrix basis_by_input_;  // its transpose: one input of every basis point per row
  Eigen::VectorXd weights_;
  Eigen::MatrixXd first_factor_;   // L1, lower triangular
  Eigen::MatrixXd second_factor_;  // L2, lower triangular; empty for the exact GP
  double jitter_ = 0.0;
};

}  // namespace auvsim
