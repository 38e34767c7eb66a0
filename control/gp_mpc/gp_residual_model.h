#pragma once
// A prediction model for the MPC with a learned residual (paper eq. 54, mean only):
//   x_{k+1} = f_nom(x_k, u_k) + E mu_GP(z_k),   z_k = selected entries of [x_k; u_k],
// where E places GP output o on model state velocity_indices[o]. It has the static interface
// MpcNlp<Model> expects (kNx, kNu, kActive, kPose, period(), templated Step), so the MPC runs it
// unchanged on doubles, Jet1 and Jet2: the GP's analytic gradient and Hessian are pushed
// through the jets by the chain rule. For the NLP's Lagrangian Hessian it also offers
// StepLagrangianHessian, which MpcNlp takes instead of a Jet2 step: the same sums without jets
// over the GP inputs. The model inputs join the nominal's nonlinear variables
// (kActive), since the GP reads them (the tracking model's u' enter its step linearly); every
// GP input must be among kActive (the NLP takes second derivatives over those only), which
// the constructor checks.

#include <algorithm>
#include <array>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "control/gp/gp_model.h"
#include "control/models/active_jet_step.h"
#include "control/models/jet.h"

namespace auvsim {
namespace gp_residual_detail {

template <class Nominal>
constexpr bool IsNominalActive(int index) {
  return std::find(Nominal::kActive.begin(), Nominal::kActive.end(), index) !=
         Nominal::kActive.end();
}

template <class Nominal>
constexpr int ActiveWithInputsCount() {
  int count = static_cast<int>(Nominal::kActive.size());
  for (int i = Nominal::kNx; i < Nominal::kNx + Nominal::kNu; ++i) {
    if (!IsNominalActive<Nominal>(i)) ++count;
  }
  return count;
}

// Nominal::kActive plus every model input, ascending.
template <class Nominal>
constexpr std::array<int, ActiveWithInputsCount<Nominal>()> ActiveWithInputs() {
  std::array<int, ActiveWithInputsCount<Nominal>()> out{};
  int n = 0;
  for (int i = 0; i < Nominal::kNx + Nominal::kNu; ++i) {
    if (IsNominalActive<Nominal>(i) || i >= Nominal::kNx) out[n++] = i;
  }
  return out;
}

}  // namespace gp_residual_detail

// The residual GP a GP-MPC predicts with. The online update replaces `model` between solves
// (same inputs, outputs and hyperparameters, a rebuilt posterior); every holder sees it.
struct ResidualGpSlot {
  std::shared_ptr<const GpModel> model;
};

template <class Nominal>
class GpResidualModel {
 public:
  static constexpr int kNx = Nominal::kNx;
  static constexpr int kNu = Nominal::kNu;
  static constexpr auto kActive = gp_residual_detail::ActiveWithInputs<Nominal>();
  static constexpr auto kPose = Nominal::kPose;

  // `gp_inputs`: index into [x; u] (u at kNx + i) of each GP input, in the model's order;
  // `velocity_indices`: the state each GP output is added to.
  GpResidualModel(Nominal nominal, std::shared_ptr<const ResidualGpSlot> slot,
                  std::vector<int> gp_inputs, std::vector<int> velocity_indices)
      : nominal_(std::move(nominal)),
        slot_(std::move(slot)),
        gp_inputs_(std::move(gp_inputs)),
        velocity_indices_(std::move(velocity_indices)) {
    std::ostringstream problem;
    const GpModel* gp = slot_ ? slot_->model.get() : nullptr;
    if (!gp || gp->empty()) {
      problem << "the GP residual model has no trained GP";
    } else if (static_cast<int>(gp_inputs_.size()) != gp->input_dimension() ||
               static_cast<int>(velocity_indices_.size()) != gp->output_dimension()) {
      problem << "the GP takes " << gp->input_dimension() << " inputs and gives "
              << gp->output_dimension() << " outputs, but " << gp_inputs_.size() << " inputs and "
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
  // A fixed GP (no online update).
  GpResidualModel(Nominal nominal, std::shared_ptr<const GpModel> gp, std::vector<int> gp_inputs,
                  std::vector<int> velocity_indices)
      : GpResidualModel(std::move(nominal),
                        std::make_shared<const ResidualGpSlot>(ResidualGpSlot{std::move(gp)}),
                        std::move(gp_inputs), std::move(velocity_indices)) {}

  double period() const { return nominal_.period(); }
  const GpModel& gp() const { return *slot_->model; }
  const Nominal& nominal() const { return nominal_; }

  // sum_i lambda_i * d^2 Step_i / d[x; u]^2, what MpcNlp's Lagrangian takes per stage, equal
  // bit for bit to summing the Jet2 step's state Hessians over kActive: the nominal's jets over
  // its own nonlinear variables only, and each GP output's Hessian placed directly (in the NLP
  // every GP input is a variable, so the chain rule through the jets only copies it).
  Eigen::Matrix<double, kNx + kNu, kNx + kNu> StepLagrangianHessian(const double* x,
                                                                    const double* u,
                                                                    const double* lambda) const {
    constexpr int kNa = static_cast<int>(kActive.size());
    constexpr int kNominalActive = static_cast<int>(Nominal::kActive.size());
    ActiveJet2<Nominal> xn[kNx];
    StepOverActiveJets(nominal_, x, u, xn);
    int nominal_slot[kNominalActive];  // where each nominal variable sits in kActive
    for (int a = 0; a < kNominalActive; ++a) nominal_slot[a] = ActiveSlot(Nominal::kActive[a]);
    const int d = static_cast<int>(gp_inputs_.size());
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, GpModel::kMaxInputs, 1> values(d);
    int gp_slot[GpModel::kMaxInputs];
    for (int j = 0; j < d; ++j) {
      const int index = gp_inputs_[j];
      values[j] = index < kNx ? x[index] : u[index - kNx];
      gp_slot[j] = ActiveSlot(index);
    }
    slot_->model->PredictMeanDerivatives(values, &mean_, &jacobian_, &hessians_);
    Eigen::Matrix<double, kNa, kNa> h = Eigen::Matrix<double, kNa, kNa>::Zero();
    Eigen::Matrix<double, kNa, kNa> state_h;
    for (int i = 0; i < kNx; ++i) {
      if (lambda[i] == 0.0) continue;
      state_h.setZero();
      for (int a = 0; a < kNominalActive; ++a) {
        for (int c = 0; c < kNominalActive; ++c) {
          state_h(nominal_slot[a], nominal_slot[c]) = xn[i].H(a, c);
        }
      }
      // The GP inputs sit in distinct slots: each output's Hessian entry lands on its own.
      for (std::size_t o = 0; o < velocity_indices_.size(); ++o) {
        if (velocity_indices_[o] != i) continue;
        for (int c = 0; c < d; ++c) {
          for (int r = 0; r < d; ++r) state_h(gp_slot[r], gp_slot[c]) += hessians_[o](r, c);
        }
      }
      h += lambda[i] * state_h;
    }
    Eigen::Matrix<double, kNx + kNu, kNx + kNu> out =
        Eigen::Matrix<double, kNx + kNu, kNx + kNu>::Zero();
    for (int a = 0; a < kNa; ++a) {
      for (int c = 0; c < kNa; ++c) out(kActive[a], kActive[c]) = h(a, c);
    }
    return out;
  }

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
    slot_->model->PredictMean(values, &mean_, nullptr);
    for (std::size_t o = 0; o < velocity_indices_.size(); ++o) {
      xn[velocity_indices_[o]] += mean_[static_cast<Eigen::Index>(o)];
    }
  }
  template <int N, class V>
  void AddResidual(const Jet1<N>* z, const V& values, Jet1<N>* xn) const {
    slot_->model->PredictMean(values, &mean_, &jacobian_);
    for (std::size_t o = 0; o < velocity_indices_.size(); ++o) {
      const auto row = static_cast<Eigen::Index>(o);
      Jet1<N> r(mean_[row]);
      for (Eigen::Index j = 0; j < jacobian_.cols(); ++j) r.g += jacobian_(row, j) * z[j].g;
      xn[velocity_indices_[o]] = xn[velocity_indices_[o]] + r;
    }
  }
  template <int N, class V>
  void AddResidual(const Jet2<N>* z, const V& values, Jet2<N>* xn) const {
    slot_->model->PredictMeanDerivatives(values, &mean_, &jacobian_, &hessians_);
    const Eigen::Index d = jacobian_.cols();
    // Chain rule with G = [g_1 .. g_d] (N x d): g = G J^T, H = G H_gp G^T + sum_j J_j h_j.
    // In the NLP every GP input is a variable itself (h_j = 0); the sum runs over the others.
    using Block = Eigen::Matrix<double, N, Eigen::Dynamic, 0, N, GpModel::kMaxInputs>;
    Block G(N, d), GH(N, d);
    int curved[GpModel::kMaxInputs];
    int curved_count = 0;
    for (Eigen::Index j = 0; j < d; ++j) {
      G.col(j) = z[j].g;
      if (!z[j].h.isZero(0.0)) curved[curved_count++] = static_cast<int>(j);
    }
    for (std::size_t o = 0; o < velocity_indices_.size(); ++o) {
      const auto row = static_cast<Eigen::Index>(o);
      Jet2<N> r(mean_[row]);
      r.g.noalias() = G * jacobian_.row(row).transpose();
      GH.noalias() = G * hessians_[o];
      r.h = Jet2<N>::PackedLower(GH * G.transpose());
      for (int c = 0; c < curved_count; ++c) r.h += jacobian_(row, curved[c]) * z[curved[c]].h;
      xn[velocity_indices_[o]] = xn[velocity_indices_[o]] + r;
    }
  }

  // The position of [x; u] index `v` in kActive.
  static int ActiveSlot(int v) {
    return static_cast<int>(std::find(kActive.begin(), kActive.end(), v) - kActive.begin());
  }

  Nominal nominal_;
  std::shared_ptr<const ResidualGpSlot> slot_;
  std::vector<int> gp_inputs_;
  std::vector<int> velocity_indices_;
  // Scratch for predictions (the NLP evaluates stages sequentially; one model per NLP).
  mutable Eigen::VectorXd mean_;
  mutable Eigen::MatrixXd jacobian_;
  mutable std::vector<Eigen::MatrixXd> hessians_;
};

}  // namespace auvsim
