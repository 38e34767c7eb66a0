#pragma once
// A prediction model for the MPC with a learned residual (paper eq. 54, mean only):
//   x_{k+1} = f_nom(x_k, u_k) + E mu_GP(z_k),   z_k = selected entries of [x_k; u_k],
// where E places GP output o on model state velocity_indices[o]. It has the static interface
// MpcNlp<Model> expects (kNx, kNu, kActive, kPose, period(), templated Step), so the MPC runs it
// unchanged on doubles, Jet1 and Jet2: the GP's analytic gradient and Hessian are pushed
// through the jets by the chain rule. The GP inputs must be among Nominal::kActive (the NLP
// takes second derivatives over those only); the constructor checks it.

#include <algorithm>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "control/gp/gp_model.h"
#include "control/models/jet.h"

namespace auvsim {

template <class Nominal>
class GpResidualModel {
 public:
  static constexpr int kNx = Nominal::kNx;
  static constexpr int kNu = Nominal::kNu;
  static constexpr auto kActive = Nominal::kActive;
  static constexpr auto kPose = Nominal::kPose;

  // `gp_inputs`: index into [x; u] (u at kNx + i) of each GP input, in the model's order;
  // `velocity_indices`: the state each GP output is added to.
  GpResidualModel(Nominal nominal, std::shared_ptr<const GpModel> gp, std::vector<int> gp_inputs,
                  std::vector<int> velocity_indices)
      : nominal_(std::move(nominal)),
        gp_(std::move(gp)),
        gp_inputs_(std::move(gp_inputs)),
        velocity_indices_(std::move(velocity_indices)) {
    std::ostringstream problem;
    if (!gp_ || gp_->empty()) {
      problem << "the GP residual model has no trained GP";
    } else if (static_cast<int>(gp_inputs_.size()) != gp_->input_dimension() ||
               static_cast<int>(velocity_indices_.size()) != gp_->output_dimension()) {
      problem << "the GP takes " << gp_->input_dimension() << " inputs and gives "
              << gp_->output_dimension() << " outputs, but " << gp_inputs_.size() << " inputs and "
              << velocity_indices_.size() << " outputs are mapped";
    } else {
      for (int index : gp_inputs_) {
        if (std::find(kActive.begin(), kActive.end(), index) == kActive.end()) {
          problem << "GP input " << index << " of [x; u] is not a nonlinear variable of the "
                  << "prediction model";
          break;
        }
      }
      for (int index : velocity_indices_) {
        if (index < 0 || index >= kNx) problem << "GP output mapped to state " << index;
      }
    }
    if (!problem.str().empty()) throw std::runtime_error(problem.str());
  }

  double period() const { return nominal_.period(); }
  const GpModel& gp() const { return *gp_; }

  template <class S>
  void Step(const S* x, const S* u, S* xn) const {
    nominal_.Step(x, u, xn);
    const int d = static_cast<int>(gp_inputs_.size());
    S z[GpModel::kMaxInputs];
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, GpModel::kMaxInputs, 1> values(d);
    for (int j = 0; j < d; ++j) {
      const int index = gp_inputs_[j];
      z[j] = index < kNx ? x[index] : u[index - kNx];
      values[j] = ValueOf(z[j]);
    }
    AddResidual(z, values, xn);
  }

 private:
  template <class V>
  void AddResidual(const double*, const V& values, double* xn) const {
    gp_->PredictMean(values, &mean_, nullptr);
    for (std::size_t o = 0; o < velocity_indices_.size(); ++o) {
      xn[velocity_indices_[o]] += mean_[static_cast<Eigen::Index>(o)];
    }
  }
  template <int N, class V>
  void AddResidual(const Jet1<N>* z, const V& values, Jet1<N>* xn) const {
    gp_->PredictMean(values, &mean_, &jacobian_);
    for (std::size_t o = 0; o < velocity_indices_.size(); ++o) {
      const auto row = static_cast<Eigen::Index>(o);
      Jet1<N> r(mean_[row]);
      for (Eigen::Index j = 0; j < jacobian_.cols(); ++j) r.g += jacobian_(row, j) * z[j].g;
      xn[velocity_indices_[o]] = xn[velocity_indices_[o]] + r;
    }
  }
  template <int N, class V>
  void AddResidual(const Jet2<N>* z, const V& values, Jet2<N>* xn) const {
    gp_->PredictMeanDerivatives(values, &mean_, &jacobian_, &hessians_);
    const Eigen::Index d = jacobian_.cols();
    for (std::size_t o = 0; o < velocity_indices_.size(); ++o) {
      const auto row = static_cast<Eigen::Index>(o);
      // Chain rule: g = sum_j J_j g_j; H = sum_jk H_jk g_j g_k^T + sum_j J_j h_j.
      Jet2<N> r(mean_[row]);
      for (Eigen::Index j = 0; j < d; ++j) {
        r.g += jacobian_(row, j) * z[j].g;
        r.h += jacobian_(row, j) * z[j].h;
        for (Eigen::Index k = 0; k < d; ++k) {
          r.h.noalias() += hessians_[o](j, k) * z[j].g * z[k].g.transpose();
        }
      }
      xn[velocity_indices_[o]] = xn[velocity_indices_[o]] + r;
    }
  }

  Nominal nominal_;
  std::shared_ptr<const GpModel> gp_;
  std::vector<int> gp_inputs_;
  std::vector<int> velocity_indices_;
  // Scratch for predictions (the NLP evaluates stages sequentially; one model per NLP).
  mutable Eigen::VectorXd mean_;
  mutable Eigen::MatrixXd jacobian_;
  mutable std::vector<Eigen::MatrixXd> hessians_;
};

}  // namespace auvsim
