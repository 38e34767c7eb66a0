#pragma once
// MpcNlp<Model>: the TNLP of mpc_nlp.h for one prediction model. Model provides kNx, kNu,
// kActive (indices of [x; u] entering the step nonlinearly), kPose (x, y, z, theta, psi indices,
// -1 when not a state) and a templated Step(x, u, x_next).

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>

#include "control/models/active_jet_step.h"
#include "control/models/jet.h"
#include "control/mpc/mpc_nlp.h"
#include "control/mpc/soft_state_rows.h"

namespace auvsim {

// Normalized ellipse/ellipsoid value for a hull ball centred `offset` along body x, in the
// obstacle's axes (identity axes give exactly the axis-aligned value: the zero terms add -0).
template <class S>
S ObstacleValue(const S pose[5], double offset, const StageObstacle& o) {
  using std::cos;
  using std::sin;
  const S ct = cos(pose[3]), st = sin(pose[3]);
  const S cp = cos(pose[4]), sp = sin(pose[4]);
  const S px = pose[0] + offset * cp * ct - o.center.x();
  const S py = pose[1] + offset * sp * ct - o.center.y();
  const Mat3& a = o.axes;
  if (o.planar) {
    const S dx = (a(0, 0) * px + a(1, 0) * py) / o.radii.x();
    const S dy = (a(0, 1) * px + a(1, 1) * py) / o.radii.y();
    return dx * dx + dy * dy - 1.0;
  }
  const S pz = pose[2] - offset * st - o.center.z();
  const S dx = (a(0, 0) * px + a(1, 0) * py + a(2, 0) * pz) / o.radii.x();
  const S dy = (a(0, 1) * px + a(1, 1) * py + a(2, 1) * pz) / o.radii.y();
  const S dz = (a(0, 2) * px + a(1, 2) * py + a(2, 2) * pz) / o.radii.z();
  const S h = dx * dx + dy * dy - 1.0;
  return h + dz * dz;
}

template <class Model>
class MpcNlp final : public MpcNlpBase {
 public:
  static constexpr int kNx = Model::kNx;
  static constexpr int kNu = Model::kNu;
  static constexpr int kNb = kNx + kNu;
  static constexpr int kNa = static_cast<int>(Model::kActive.size());
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;

  MpcNlp(const Model& model, const MpcConfig& config)
      : model_(model), config_(config), soft_(config, Model::kPose[2], Model::kPose[3]) {
    p_ = config.horizon;
    balls_ = static_cast<int>(config.ball_offsets.size());
    rows_per_stage_ = config.obstacle_slots * balls_;
    n_ = p_ * kNb + kNx + p_ * rows_per_stage_ + p_ * soft_.size();
    m_ = p_ * kNx + p_ * rows_per_stage_ + p_ * soft_.size();
    // Soft state bounds replace the hard ones (the configured bounds stay for guidance).
    hard_min_ = config.state_min;
    hard_max_ = config.state_max;
    if (config.soft_state_bounds) {
      hard_min_.setConstant(-std::numeric_limits<double>::infinity());
      hard_max_.setConstant(std::numeric_limits<double>::infinity());
    }
    for (int q = 0; q < 5; ++q) {
      if (Model::kPose[q] >= 0) pose_vars_.push_back(q);
    }
    z_.assign(n_, 0.0);
    zl_.assign(n_, 0.0);
    zu_.assign(n_, 0.0);
    lambda_.assign(m_, 0.0);
    steps_.resize(p_);
    obstacle_jets_.resize((p_ + 1) * rows_per_stage_);
    obstacle_jet_ready_.assign(obstacle_jets_.size(), 0);
  }

  int StateSize() const override { return kNx; }
  int InputSize() const override { return kNu; }

  void SetParameters(const MpcParameters& parameters) override {
    par_ = parameters;
    cached_point_.clear();  // the cached obstacle jets are the old parameters'
  }

  bool HasSolution() const override { return has_solution_; }
  bool LastSolveSucceeded() const override { return last_ok_; }
  bool LastSolveInexact() const override { return last_inexact_; }
  Ipopt::SolverReturn LastStatus() const override { return last_status_; }
  void ForgetSolution() override {
    has_solution_ = false;
    qp_rows_.valid = false;
  }

  Eigen::VectorXd SolutionInput(int k) const override {
    k = std::clamp(k, 0, p_ - 1);
    return Eigen::Map<const Eigen::VectorXd>(&sol_[U(k)], kNu);
  }
  Eigen::VectorXd SolutionState(int k) const override {
    k = std::clamp(k, 0, p_);
    return Eigen::Map<const Eigen::VectorXd>(&sol_[X(k)], kNx);
  }
  double MaxSlack() const override {
    double s = 0.0;
    for (int i = p_ * kNb + kNx; i < SoftSlack(1, 0); ++i) s = std::max(s, sol_[i]);
    return s;
  }
  StateSlack MaxStateSlack() const override {
    StateSlack out;
    for (int k = 1; k <= p_; ++k) {
      for (int r = 0; r < soft_.size(); ++r) {
        double& worst = soft_.IsSeabed(r) ? out.seabed : out.bounds;
        worst = std::max(worst, sol_[SoftSlack(k, r)]);
      }
    }
    return out;
  }

  Eigen::MatrixXd StateJacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override {
    StepDerivatives step;
    EvaluateStep(x.data(), u.data(), &step);
    return step.jacobian.template leftCols<kNx>();
  }

  bool PrepareStart(int steps, bool resimulate = true) override {
    if (has_solution_ && steps >= 1) {
      ShiftFromSolution(steps);
      SetInitialState();
      if (resimulate) ResimulateStates();
      return true;
    }
    Rollout();
    qp_rows_.valid = false;  // the rollout is no neighbour of the last QP's point
    return false;
  }

  SqpStepOutcome SqpStep(const RiccatiIpm& qp_solver) override {
    SqpStepOutcome out;
    using Clock = std::chrono::steady_clock;
    const Clock::time_point start = Clock::now();
    const OcpQp& qp = LinearizedQp();
    const Clock::time_point linearized = Clock::now();
    const QpResult r = qp_solver.Solve(qp, qp_rows_.valid ? &QpStartFromLastSolution(qp) : nullptr);
    out.linearize_ms = std::chrono::duration<double, std::milli>(linearized - start).count();
    out.qp_ms = std::chrono::duration<double, std::milli>(Clock::now() - linearized).count();
    out.qp_iterations = r.iterations;
    out.status = QpStatusName(r.status);
    if (!r.message.empty()) out.status += ": " + r.message;
    if (!r.warm_start.empty()) out.status += " (" + r.warm_start + ")";
    KeepQpRows(r);
    last_ok_ = r.ok();
    last_inexact_ = !r.ok() && IsFeasibleStep(r);
    last_status_ = r.ok()          ? Ipopt::SUCCESS
                   : last_inexact_ ? Ipopt::MAXITER_EXCEEDED
                                   : Ipopt::ERROR_IN_STEP_COMPUTATION;
    if (!last_ok_ && !last_inexact_) return out;
    out.ok = last_ok_;
    out.inexact = last_inexact_;
    const OcpQpIterate& w = r.solution;
    for (int k = 0; k <= p_; ++k) {
      for (int i = 0; i < kNx; ++i) {
        out.step_norm = std::max(out.step_norm, std::abs(w.x[k][i]));
        z_[X(k) + i] += w.x[k][i];
      }
      if (k == p_) break;
      for (int i = 0; i < kNu; ++i) {
        out.step_norm = std::max(out.step_norm, std::abs(w.u[k][i]));
        z_[U(k) + i] += w.u[k][i];
      }
      for (int j = 0; j < config_.obstacle_slots; ++j) {
        for (int b = 0; b < balls_; ++b) {
          z_[Slack(k + 1, j, b)] = w.u[k][kNu + j * balls_ + b];
        }
      }
      for (int r = 0; r < soft_.size(); ++r) {
        z_[SoftSlack(k + 1, r)] = w.u[k][kNu + rows_per_stage_ + r];
      }
    }
    sol_ = z_;
    sol_zl_.assign(n_, 0.0);
    sol_zu_.assign(n_, 0.0);
    // The QP's dynamics multipliers are the NLP's (Ipopt's sign: pi = -lambda); the next step's
    // Hessian takes the dynamics curvature with them. The obstacle rows stay Gauss-Newton.
    // An inexact step's multipliers are not converged (stationarity is what its QP is short of,
    // by up to 1e19 on the paper tracking worlds): they are dropped, so the next step's Hessian
    // is Gauss-Newton, as after a cold start. (Measured on track_sinusoid / track_spiral, mean
    // tracking error against Ipopt's 5.36 / 2.90 m: 5.39 / 3.16 m; the unconverged multipliers
    // gave 6.25 / 2.76 m, keeping the last converged ones, shifted ever further, 5.31 / 4.31 m.)
    sol_lambda_.assign(m_, 0.0);
    if (last_ok_) {
      for (int k = 0; k < p_; ++k) {
        for (int i = 0; i < kNx; ++i) sol_lambda_[k * kNx + i] = -w.pi[k + 1][i];
      }
    }
    lambda_ = sol_lambda_;
    sol_slot_ids_ = par_.slot_ids;
    has_solution_ = true;
    return out;
  }

  // ------------------------------------------------------------------ TNLP
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_;
    m = m_;
    nnz_jac_g =
        p_ * kNx * (kNb + 1) + p_ * rows_per_stage_ * (2 * static_cast<int>(pose_vars_.size()) + 1);
    for (int r = 0; r < soft_.size(); ++r) {
      nnz_jac_g += p_ * (static_cast<int>(soft_.States(r).size()) + 1);
    }
    nnz_h_lag = p_ * kNb * (kNb + 1) / 2 + kNx * (kNx + 1) / 2 + (p_ - 1) * kNu +
                p_ * rows_per_stage_ + p_ * soft_.size();
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    const double big = 2e19;
    auto finite = [big](double v) { return std::isfinite(v) ? v : (v > 0 ? big : -big); };
    for (int k = 0; k <= p_; ++k) {
      for (int i = 0; i < kNx; ++i) {
        if (k == 0) {
          x_l[X(k) + i] = x_u[X(k) + i] = par_.x0[i];
        } else {
          // A measured state already outside a bound keeps that level allowed: with x_0
          // pinned, the nominal bound could make the NLP structurally infeasible.
          x_l[X(k) + i] = finite(StateLower(i));
          x_u[X(k) + i] = finite(StateUpper(i));
        }
      }
      if (k == p_) break;
      for (int i = 0; i < kNu; ++i) {
        x_l[U(k) + i] = config_.input_min[i];
        x_u[U(k) + i] = config_.input_max[i];
      }
    }
    for (int i = p_ * kNb + kNx; i < n_; ++i) {
      x_l[i] = 0.0;
      x_u[i] = big;
    }
    for (int r = 0; r < p_ * kNx; ++r) g_l[r] = g_u[r] = 0.0;
    for (int r = p_ * kNx; r < m_; ++r) {
      g_l[r] = 0.0;
      g_u[r] = big;
    }
    return true;
  }

  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index, bool init_lambda, Number* lambda) override {
    if (init_x) std::copy(z_.begin(), z_.end(), x);
    if (init_z) {
      std::copy(zl_.begin(), zl_.end(), z_L);
      std::copy(zu_.begin(), zu_.end(), z_U);
    }
    if (init_lambda) std::copy(lambda_.begin(), lambda_.end(), lambda);
    return true;
  }

  bool eval_f(Index, const Number* z, bool, Number& obj) override {
    ScopedCallbackTimer timer(&callback_times_.f);
    double f = 0.0;
    for (int k = 0; k < p_; ++k) {
      const double* x = z + X(k + 1);
      for (int i = 0; i < kNx; ++i) {
        const double e = x[i] - par_.x_ref[k + 1][i];
        f += config_.Q[i] * e * e;
      }
      const double* u = z + U(k);
      for (int i = 0; i < kNu; ++i) {
        const double du = u[i] - PreviousInput(z, k, i);
        f += config_.R[i] * u[i] * u[i] + config_.S[i] * du * du;
      }
    }
    for (int i = p_ * kNb + kNx; i < SoftSlack(1, 0); ++i) {
      f += config_.slack_penalty * (z[i] + z[i] * z[i]);
    }
    for (int k = 1; k <= p_; ++k) {
      for (int r = 0; r < soft_.size(); ++r) {
        const double v = z[SoftSlack(k, r)];
        f += soft_.Penalty(r) * (v + v * v);
      }
    }
    obj = f;
    return true;
  }

  bool eval_grad_f(Index, const Number* z, bool, Number* grad) override {
    ScopedCallbackTimer timer(&callback_times_.grad_f);
    std::fill(grad, grad + n_, 0.0);
    for (int k = 0; k < p_; ++k) {
      const double* x = z + X(k + 1);
      for (int i = 0; i < kNx; ++i) {
        grad[X(k + 1) + i] = 2.0 * config_.Q[i] * (x[i] - par_.x_ref[k + 1][i]);
      }
      const double* u = z + U(k);
      for (int i = 0; i < kNu; ++i) {
        const double du = u[i] - PreviousInput(z, k, i);
        grad[U(k) + i] += 2.0 * config_.R[i] * u[i] + 2.0 * config_.S[i] * du;
        if (k > 0) grad[U(k - 1) + i] -= 2.0 * config_.S[i] * du;
      }
    }
    for (int i = p_ * kNb + kNx; i < SoftSlack(1, 0); ++i) {
      grad[i] = config_.slack_penalty * (1.0 + 2.0 * z[i]);
    }
    for (int k = 1; k <= p_; ++k) {
      for (int r = 0; r < soft_.size(); ++r) {
        grad[SoftSlack(k, r)] = soft_.Penalty(r) * (1.0 + 2.0 * z[SoftSlack(k, r)]);
      }
    }
    return true;
  }

  bool eval_g(Index, const Number* z, bool, Index, Number* g) override {
    ScopedCallbackTimer timer(&callback_times_.g);
    UsePoint(z);
    const std::vector<StepDerivatives>& steps = StepsAtPoint();
    for (int k = 0; k < p_; ++k) {
      for (int i = 0; i < kNx; ++i) g[k * kNx + i] = z[X(k + 1) + i] - steps[k].value[i];
    }
    for (int k = 1; k <= p_; ++k) {
      for (int j = 0; j < config_.obstacle_slots; ++j) {
        for (int b = 0; b < balls_; ++b) {
          double value = z[Slack(k, j, b)];
          if (Enabled(j)) {
            value +=
                H(z + X(k), k, j, b) - (1.0 - config_.cbf_gamma) * H(z + X(k - 1), k - 1, j, b);
          }
          g[ObsRow(k, j, b)] = value;
        }
      }
      for (int r = 0; r < soft_.size(); ++r) {
        g[SoftRow(k, r)] = soft_.Value(r, z + X(k), par_.x0) + z[SoftSlack(k, r)];
      }
    }
    return true;
  }

  bool eval_jac_g(Index, const Number* z, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    ScopedCallbackTimer timer(&callback_times_.jac_g);
    if (values) UsePoint(z);
    int e = 0;
    const double decay = 1.0 - config_.cbf_gamma;
    for (int k = 0; k < p_; ++k) {
      const Eigen::Matrix<double, kNx, kNb>* J = values ? &StepsAtPoint()[k].jacobian : nullptr;
      for (int i = 0; i < kNx; ++i) {
        const int row = k * kNx + i;
        for (int c = 0; c < kNb; ++c) {
          if (values) {
            values[e++] = -(*J)(i, c);
          } else {
            iRow[e] = row;
            jCol[e++] = X(k) + c;
          }
        }
        if (values) {
          values[e++] = 1.0;
        } else {
          iRow[e] = row;
          jCol[e++] = X(k + 1) + i;
        }
      }
    }
    for (int k = 1; k <= p_; ++k) {
      for (int j = 0; j < config_.obstacle_slots; ++j) {
        for (int b = 0; b < balls_; ++b) {
          const int row = ObsRow(k, j, b);
          const bool enabled = values && Enabled(j);
          const Jet2<5>* hk = enabled ? &ObstacleJetAtPoint(k, j, b) : nullptr;
          const Jet2<5>* hprev = enabled ? &ObstacleJetAtPoint(k - 1, j, b) : nullptr;
          for (int q : pose_vars_) {
            if (values) {
              values[e++] = enabled ? hk->g[q] : 0.0;
            } else {
              iRow[e] = row;
              jCol[e++] = X(k) + Model::kPose[q];
            }
          }
          for (int q : pose_vars_) {
            if (values) {
              values[e++] = enabled ? -decay * hprev->g[q] : 0.0;
            } else {
              iRow[e] = row;
              jCol[e++] = X(k - 1) + Model::kPose[q];
            }
          }
          if (values) {
            values[e++] = 1.0;
          } else {
            iRow[e] = row;
            jCol[e++] = Slack(k, j, b);
          }
        }
      }
      for (int r = 0; r < soft_.size(); ++r) {
        const std::vector<int>& states = soft_.States(r);
        if (values) {
          soft_.Gradient(r, z + X(k), values + e);
          e += static_cast<int>(states.size());
          values[e++] = 1.0;
        } else {
          for (int i : states) {
            iRow[e] = SoftRow(k, r);
            jCol[e++] = X(k) + i;
          }
          iRow[e] = SoftRow(k, r);
          jCol[e++] = SoftSlack(k, r);
        }
      }
    }
    return true;
  }

  bool eval_h(Index, const Number* z, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* iRow, Index* jCol, Number* values) override {
    ScopedCallbackTimer timer(&callback_times_.h);
    if (!values) {
      int e = 0;
      for (int k = 0; k <= p_; ++k) {
        const int size = k < p_ ? kNb : kNx;
        for (int r = 0; r < size; ++r) {
          for (int c = 0; c <= r; ++c) {
            iRow[e] = X(k) + r;
            jCol[e++] = X(k) + c;
          }
        }
      }
      for (int k = 1; k < p_; ++k) {
        for (int i = 0; i < kNu; ++i) {
          iRow[e] = U(k) + i;
          jCol[e++] = U(k - 1) + i;
        }
      }
      for (int i = p_ * kNb + kNx; i < n_; ++i) {  // obstacle slacks, then soft-row slacks
        iRow[e] = jCol[e] = i;
        ++e;
      }
      return true;
    }
    UsePoint(z);
    std::vector<Eigen::Matrix<double, kNb, kNb>> blocks(p_ + 1);
    for (auto& block : blocks) block.setZero();
    for (int k = 0; k < p_; ++k) {
      auto& B = blocks[k];
      if (k > 0) {
        for (int i = 0; i < kNx; ++i) B(i, i) += 2.0 * obj_factor * config_.Q[i];
      }
      for (int i = 0; i < kNu; ++i) {
        double d = config_.R[i] + config_.S[i] + (k < p_ - 1 ? config_.S[i] : 0.0);
        B(kNx + i, kNx + i) += 2.0 * obj_factor * d;
      }
      // Zero multipliers weigh the step's curvature by zero: the pass is skipped, same block.
      if (AnyNonzero(lambda + k * kNx)) {
        B -= StepLagrangianHessian(z + X(k), z + U(k), lambda + k * kNx);
      }
    }
    for (int i = 0; i < kNx; ++i) blocks[p_](i, i) += 2.0 * obj_factor * config_.Q[i];
    const double decay = 1.0 - config_.cbf_gamma;
    for (int k = 1; k <= p_; ++k) {
      for (int j = 0; j < config_.obstacle_slots; ++j) {
        if (!Enabled(j)) continue;
        for (int b = 0; b < balls_; ++b) {
          const double mu = lambda[ObsRow(k, j, b)];
          if (mu == 0.0) continue;
          AddPoseHessian(ObstacleJetAtPoint(k, j, b), mu, &blocks[k]);
          if (decay != 0.0)
            AddPoseHessian(ObstacleJetAtPoint(k - 1, j, b), -mu * decay, &blocks[k - 1]);
        }
      }
      for (int r = 0; r < soft_.size(); ++r) {
        const double curvature = soft_.PitchCurvature(r, z + X(k));
        if (curvature != 0.0) {
          blocks[k](Model::kPose[3], Model::kPose[3]) += lambda[SoftRow(k, r)] * curvature;
        }
      }
    }
    int e = 0;
    for (int k = 0; k <= p_; ++k) {
      const int size = k < p_ ? kNb : kNx;
      for (int r = 0; r < size; ++r) {
        for (int c = 0; c <= r; ++c) values[e++] = blocks[k](r, c);
      }
    }
    for (int k = 1; k < p_; ++k) {
      for (int i = 0; i < kNu; ++i) values[e++] = -2.0 * obj_factor * config_.S[i];
    }
    for (int i = p_ * kNb + kNx; i < SoftSlack(1, 0); ++i)
      values[e++] = 2.0 * obj_factor * config_.slack_penalty;
    for (int k = 1; k <= p_; ++k) {
      for (int r = 0; r < soft_.size(); ++r) values[e++] = 2.0 * obj_factor * soft_.Penalty(r);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* z, const Number* z_L,
                         const Number* z_U, Index, const Number*, const Number* lambda, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    last_status_ = status;
    last_ok_ = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    // An iterate cut off by the iteration or time limit is still a usable (suboptimal) plan
    // when it satisfies the constraints; bounds hold at every interior-point iterate. The
    // constraints are re-evaluated here: a stop inside the restoration phase hands over `g`
    // values that are not the original problem's.
    last_inexact_ = false;
    if (!last_ok_ && (status == Ipopt::MAXITER_EXCEEDED || status == Ipopt::CPUTIME_EXCEEDED)) {
      std::vector<double> constraints(m_);
      last_inexact_ = eval_g(n_, z, true, m_, constraints.data()) &&
                      MaxViolation(constraints.data()) <= kUsableViolation;
    }
    if (!last_ok_ && !last_inexact_) return;
    sol_.assign(z, z + n_);
    sol_zl_.assign(z_L, z_L + n_);
    sol_zu_.assign(z_U, z_U + n_);
    sol_lambda_.assign(lambda, lambda + m_);
    sol_slot_ids_ = par_.slot_ids;
    has_solution_ = true;
  }

 private:
  int X(int k) const { return k * kNb; }
  int U(int k) const { return k * kNb + kNx; }
  int Slack(int k, int j, int b) const {
    return p_ * kNb + kNx + ((k - 1) * config_.obstacle_slots + j) * balls_ + b;
  }
  int ObsRow(int k, int j, int b) const {
    return p_ * kNx + ((k - 1) * config_.obstacle_slots + j) * balls_ + b;
  }
  // The soft state rows of stage k = 1..p and their slacks, after the obstacle ones.
  int SoftSlack(int k, int r) const {
    return p_ * kNb + kNx + p_ * rows_per_stage_ + (k - 1) * soft_.size() + r;
  }
  int SoftRow(int k, int r) const {
    return p_ * kNx + p_ * rows_per_stage_ + (k - 1) * soft_.size() + r;
  }
  static constexpr double kUsableViolation = 1e-4;
  // Whether a QP the interior point left unconverged (iteration limit) stopped at a feasible step:
  // its iterate satisfies the linearised dynamics and the inequality rows (bounds, linearised
  // obstacle and soft rows) to kFeasibleStepViolation, so only optimality is short. Such a step is
  // applied, as an inexact solve (acados' SQP-RTI applies HPIPM's max-iteration iterate likewise,
  // unchecked). The limit is hit where the QP is degenerate, e.g. on the paper tracking worlds a
  // measured surge above its 1.55 m/s bound, with u' >= 0, leaves the QP one feasible surge
  // (u' = 0, the bound relaxed to the measured speed) and no interior; the interior point then
  // drives complementarity to 1e-30 with stationarity stuck. Rejecting those steps applied the
  // stored plan ever further down its stages until it ran out (988 of 1000 periods failed,
  // 64.9 m mean tracking error on track_sinusoid). Any other status (infeasible, not convex,
  // numerical error) is rejected: the controller keeps the stored plan.
  static constexpr double kFeasibleStepViolation = 1e-8;
  static bool IsFeasibleStep(const QpResult& r) {
    return r.status == QpStatus::kMaxIterations && r.residuals.dynamics <= kFeasibleStepViolation &&
           r.residuals.inequality <= kFeasibleStepViolation && AllFinite(r.solution);
  }
  static bool AllFinite(const OcpQpIterate& w) {
    for (size_t k = 0; k < w.x.size(); ++k) {
      if (!w.x[k].allFinite() || !w.u[k].allFinite()) return false;
    }
    return true;
  }
  double MaxViolation(const Number* g) const {
    double v = 0.0;
    for (int r = 0; r < p_ * kNx; ++r) v = std::max(v, std::abs(g[r]));
    for (int r = p_ * kNx; r < m_; ++r) v = std::max(v, -g[r]);
    return v;
  }
  bool Enabled(int slot) const { return par_.obstacles[0][slot].enabled; }
  double PreviousInput(const Number* z, int k, int i) const {
    return k == 0 ? par_.u_prev[i] : z[U(k - 1) + i];
  }
  // The bounds of state i at stages 1..p: the configured ones relaxed to the measured state
  // (get_bounds_info says why); the NLP, the warm start and the SQP's QP share them.
  double StateLower(int i) const { return std::min(hard_min_[i], par_.x0[i]); }
  double StateUpper(int i) const { return std::max(hard_max_[i], par_.x0[i]); }

  template <class S>
  void Pose(const S* x, S pose[5]) const {
    for (int q = 0; q < 5; ++q) pose[q] = Model::kPose[q] >= 0 ? x[Model::kPose[q]] : S(0.0);
  }
  double H(const double* x, int k, int j, int b) const {
    double pose[5];
    Pose(x, pose);
    return ObstacleValue(pose, config_.ball_offsets[b], par_.obstacles[k][j]);
  }
  Jet2<5> HJet(const double* x, int k, int j, int b) const {
    Jet2<5> pose[5];
    for (int q = 0; q < 5; ++q) {
      pose[q] = Model::kPose[q] >= 0 ? Jet2<5>::Variable(x[Model::kPose[q]], q) : Jet2<5>(0.0);
    }
    return ObstacleValue(pose, config_.ball_offsets[b], par_.obstacles[k][j]);
  }
  void AddPoseHessian(const Jet2<5>& h, double weight,
                      Eigen::Matrix<double, kNb, kNb>* block) const {
    for (int a : pose_vars_) {
      for (int c : pose_vars_) (*block)(Model::kPose[a], Model::kPose[c]) += weight * h.H(a, c);
    }
  }

  // f(x, u) and its Jacobian over [x; u] from one Jet1 pass. The jets' value arithmetic is the
  // double step's operation for operation, so `value` equals model_.Step bit for bit
  // (MpcNlpCacheTest in mpc_derivatives_test checks it).
  struct StepDerivatives {
    Eigen::Matrix<double, kNx, 1> value;
    Eigen::Matrix<double, kNx, kNb> jacobian;
  };
  void EvaluateStep(const double* x, const double* u, StepDerivatives* out) const {
    using J1 = Jet1<kNb>;
    J1 xs[kNx], us[kNu], xn[kNx];
    for (int i = 0; i < kNx; ++i) xs[i] = J1::Variable(x[i], i);
    for (int i = 0; i < kNu; ++i) us[i] = J1::Variable(u[i], kNx + i);
    model_.Step(xs, us, xn);
    for (int i = 0; i < kNx; ++i) {
      out->value[i] = xn[i].v;
      out->jacobian.row(i) = xn[i].g.transpose();
    }
  }
  static bool AnyNonzero(const double* stage_lambda) {
    return std::any_of(stage_lambda, stage_lambda + kNx, [](double l) { return l != 0.0; });
  }

  // The per-point cache of the Ipopt callbacks (and of the SQP step's linearisation): Ipopt
  // evaluates g, the Jacobian and the Hessian at one point, so each stage's step (value and
  // Jacobian, one pass) and each obstacle jet are computed once per point and shared. The key is
  // the point's values, not Ipopt's new_x: in every solve Ipopt passes new_x false to the first
  // Jacobian (after the gradient, at a point this NLP has not evaluated under the new parameters)
  // and new_x true to the g that follows at that same point. SetParameters drops the cache (the
  // obstacle jets depend on it, and a GP model's online update happens between solves).
  void UsePoint(const Number* z) {
    if (static_cast<int>(cached_point_.size()) == n_ &&
        std::equal(z, z + n_, cached_point_.begin()))
      return;
    cached_point_.assign(z, z + n_);
    steps_ready_ = false;
    std::fill(obstacle_jet_ready_.begin(), obstacle_jet_ready_.end(), 0);
  }
  const std::vector<StepDerivatives>& StepsAtPoint() {
    if (!steps_ready_) {
      const double* z = cached_point_.data();
      for (int k = 0; k < p_; ++k) EvaluateStep(z + X(k), z + U(k), &steps_[k]);
      steps_ready_ = true;
    }
    return steps_;
  }
  // The obstacle jet of slot j, ball b at stage k = 0..p of the cached point.
  const Jet2<5>& ObstacleJetAtPoint(int k, int j, int b) {
    const int index = (k * config_.obstacle_slots + j) * balls_ + b;
    if (!obstacle_jet_ready_[index]) {
      obstacle_jets_[index] = HJet(cached_point_.data() + X(k), k, j, b);
      obstacle_jet_ready_[index] = 1;
    }
    return obstacle_jets_[index];
  }

  // sum_i lambda_i * Hessian(f_i) over the block [x; u]: the model's own when it has one (the GP
  // residual model places each output's Hessian without carrying it through jets), else by
  // jets.
  Eigen::Matrix<double, kNb, kNb> StepLagrangianHessian(const double* x, const double* u,
                                                        const double* lambda) const {
    if constexpr (requires { model_.StepLagrangianHessian(x, u, lambda); }) {
      return model_.StepLagrangianHessian(x, u, lambda);
    }
    ActiveJet2<Model> xn[kNx];
    StepOverActiveJets(model_, x, u, xn);
    using J2 = ActiveJet2<Model>;
    typename J2::Packed packed = J2::Packed::Zero();
    for (int i = 0; i < kNx; ++i) {
      if (lambda[i] != 0.0) packed += lambda[i] * xn[i].h;
    }
    const Eigen::Matrix<double, kNa, kNa> h = J2::Unpacked(packed);
    Eigen::Matrix<double, kNb, kNb> out = Eigen::Matrix<double, kNb, kNb>::Zero();
    for (int a = 0; a < kNa; ++a) {
      for (int c = 0; c < kNa; ++c) out(Model::kActive[a], Model::kActive[c]) = h(a, c);
    }
    return out;
  }

  // The positive semidefinite part of a symmetric matrix over [x; u] (negative eigenvalues
  // dropped), so the QP stays convex; the stage's cost Hessian is positive semidefinite on its
  // own. `m` is zero outside the active variables' rows and columns (StepLagrangianHessian), so
  // the eigen-solve runs on their block alone (6 of 8 variables in the horizontal model, 9 of 18
  // in the 6-DOF one): the same part, the zero rows adding zero eigenvalues.
  static Eigen::Matrix<double, kNb, kNb> ConvexPart(const Eigen::Matrix<double, kNb, kNb>& m) {
    Eigen::Matrix<double, kNa, kNa> active;
    for (int a = 0; a < kNa; ++a) {
      for (int c = 0; c < kNa; ++c) active(a, c) = m(Model::kActive[a], Model::kActive[c]);
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kNa, kNa>> eig(active);
    const auto& v = eig.eigenvectors();
    const Eigen::Matrix<double, kNa, kNa> part =
        v * eig.eigenvalues().cwiseMax(0.0).asDiagonal() * v.transpose();
    Eigen::Matrix<double, kNb, kNb> out = Eigen::Matrix<double, kNb, kNb>::Zero();
    for (int a = 0; a < kNa; ++a) {
      for (int c = 0; c < kNa; ++c) out(Model::kActive[a], Model::kActive[c]) = part(a, c);
    }
    return out;
  }

  // The QP of one SQP step around the starting point z_ (x-bar, u-bar), in the step
  // (Delta x, Delta u) and the absolute slacks. The input-change cost couples u_k and u_{k-1}, so
  // the QP's stage state is [Delta x_k; Delta u_{k-1}] (fixed at 0 for k = 0) and its stage
  // input [Delta u_k; slacks of the obstacle rows at stage k+1; slacks of its soft state rows].
  // Those rows are written at stage k through the linearized dynamics, so the CBF form
  // h(x_{k+1}) - (1 - gamma) h(x_k) stays stage-wise and stage p needs no input. Costs follow
  // eval_f (no 1/2): Hessians 2Q, 2R, 2S, 2 rho, plus the convex part of the dynamics' curvature
  // under the last step's multipliers (lambda_): with the goal far ahead the position costates
  // are large, and without that curvature (Gauss-Newton) heading changes look almost free to the
  // QP, whose full steps then throw the rudder from bound to bound.
  // The QP is linearized_qp_, filled in place: its blocks keep their storage from one control
  // period to the next (the sizes repeat).
  const OcpQp& LinearizedQp() {
    constexpr int kNxAug = kNx + kNu;  // the QP's stage state [Delta x_k; Delta u_{k-1}]
    const int ns = rows_per_stage_;
    const int nsoft = soft_.size();
    const double decay = 1.0 - config_.cbf_gamma;
    OcpQp& qp = linearized_qp_;
    qp.x0.setZero(kNxAug);
    qp.stages.resize(p_ + 1);
    qp_row_meanings_.resize(p_ + 1);
    int bound_rows = 0;  // the finite state bounds' rows (stages 1..p)
    for (int i = 0; i < kNx; ++i) {
      bound_rows += std::isfinite(StateLower(i)) + std::isfinite(StateUpper(i));
    }
    int enabled = 0;
    for (int j = 0; j < config_.obstacle_slots; ++j) enabled += Enabled(j);
    // The step and obstacle jets of the point, from the callbacks' cache: stage k's obstacle rows
    // read the jets of stages k and k + 1, each evaluated once.
    UsePoint(z_.data());
    const std::vector<StepDerivatives>& steps = StepsAtPoint();
    for (int k = 0; k <= p_; ++k) {
      const bool last = k == p_;
      const int nv = last ? 0 : kNu + ns + nsoft;
      const int rows =
          (k > 0 ? bound_rows : 0) + (last ? 0 : 2 * kNu + ns + enabled * balls_ + 2 * nsoft);
      OcpQpStage& st = qp.stages[k];
      st.SetZero(kNxAug, nv, rows, last);
      std::vector<int>& meaning = qp_row_meanings_[k];
      meaning.resize(rows);
      const double* x = &z_[X(k)];
      int row = 0;
      if (k > 0) {
        for (int i = 0; i < kNx; ++i) {
          st.Q(i, i) = 2.0 * config_.Q[i];
          st.q[i] = 2.0 * config_.Q[i] * (x[i] - par_.x_ref[k][i]);
          // Hard state bounds, relaxed to the measured state as in get_bounds_info.
          const double lo = StateLower(i);
          const double hi = StateUpper(i);
          if (std::isfinite(lo)) {
            meaning[row] = MeaningOfStateBound(i, false);
            st.C(row, i) = 1.0;
            st.d[row++] = lo - x[i];
          }
          if (std::isfinite(hi)) {
            meaning[row] = MeaningOfStateBound(i, true);
            st.C(row, i) = -1.0;
            st.d[row++] = x[i] - hi;
          }
        }
      }
      if (!last) {
        const double* u = &z_[U(k)];
        const StepDerivatives& step = steps[k];
        const Eigen::Matrix<double, kNx, kNb>& J = step.jacobian;
        // Zero multipliers (a cold start) give a zero curvature: nothing to add, no eigen-solve.
        if (AnyNonzero(&lambda_[k * kNx])) {
          const Eigen::Matrix<double, kNb, kNb> curvature =
              ConvexPart(-StepLagrangianHessian(x, u, &lambda_[k * kNx]));
          st.Q.template topLeftCorner<kNx, kNx>() += curvature.template topLeftCorner<kNx, kNx>();
          st.S.template topLeftCorner<kNu, kNx>() +=
              curvature.template bottomLeftCorner<kNu, kNx>();
          st.R.template topLeftCorner<kNu, kNu>() +=
              curvature.template bottomRightCorner<kNu, kNu>();
        }
        st.A.template topLeftCorner<kNx, kNx>() = J.template leftCols<kNx>();
        st.B.template topLeftCorner<kNx, kNu>() = J.template rightCols<kNu>();
        for (int i = 0; i < kNu; ++i) st.B(kNx + i, i) = 1.0;
        for (int i = 0; i < kNx; ++i) st.b[i] = step.value[i] - z_[X(k + 1) + i];
        for (int i = 0; i < kNu; ++i) {
          const double du = u[i] - PreviousInput(z_.data(), k, i);
          st.R(i, i) += 2.0 * (config_.R[i] + config_.S[i]);
          st.r[i] = 2.0 * config_.R[i] * u[i] + 2.0 * config_.S[i] * du;
          if (k > 0) {
            st.Q(kNx + i, kNx + i) += 2.0 * config_.S[i];
            st.q[kNx + i] -= 2.0 * config_.S[i] * du;
            st.S(i, kNx + i) = -2.0 * config_.S[i];
          }
          meaning[row] = MeaningOfInputBound(i, false);
          st.D(row, i) = 1.0;
          st.d[row++] = config_.input_min[i] - u[i];
          meaning[row] = MeaningOfInputBound(i, true);
          st.D(row, i) = -1.0;
          st.d[row++] = u[i] - config_.input_max[i];
        }
        for (int s = 0; s < ns; ++s) {
          st.R(kNu + s, kNu + s) = 2.0 * config_.slack_penalty;
          st.r[kNu + s] = config_.slack_penalty;
          meaning[row] = MeaningOfObstacleSlack(s);
          st.D(row, kNu + s) = 1.0;
          st.d[row++] = 0.0;
        }
        for (int j = 0; j < config_.obstacle_slots; ++j) {
          if (!Enabled(j)) continue;
          for (int b = 0; b < balls_; ++b) {
            const Jet2<5>& next = ObstacleJetAtPoint(k + 1, j, b);
            const Jet2<5>& now = ObstacleJetAtPoint(k, j, b);
            Eigen::Matrix<double, 1, kNx> g_next = Eigen::Matrix<double, 1, kNx>::Zero();
            Eigen::Matrix<double, 1, kNx> g_now = Eigen::Matrix<double, 1, kNx>::Zero();
            for (int q : pose_vars_) {
              g_next[Model::kPose[q]] = next.g[q];
              g_now[Model::kPose[q]] = now.g[q];
            }
            const int s = j * balls_ + b;
            meaning[row] = MeaningOfObstacle(s);
            st.C.row(row).template head<kNx>() =
                g_next * J.template leftCols<kNx>() - decay * g_now;
            st.D.row(row).template head<kNu>() = g_next * J.template rightCols<kNu>();
            st.D(row, kNu + s) = 1.0;
            st.d[row++] = -(next.v + g_next.dot(st.b.template head<kNx>()) - decay * now.v);
          }
        }
        AddSoftRows(k, J, &st, &meaning, &row);
      }
      if (row != rows) throw std::logic_error("LinearizedQp: stage rows miscounted");
    }
    return qp;
  }

  // Stage k's part of LinearizedQp for the soft state rows of stage k + 1: c(x_{k+1}) + s >= 0
  // linearized through the dynamics (Jacobian J, defect st->b), and s >= 0 with its penalty.
  void AddSoftRows(int k, const Eigen::Matrix<double, kNx, kNb>& J, OcpQpStage* st,
                   std::vector<int>* meaning, int* row) const {
    const int first = kNu + rows_per_stage_;
    const double* next = &z_[X(k + 1)];
    for (int r = 0; r < soft_.size(); ++r) {
      const int v = first + r;
      st->R(v, v) = 2.0 * soft_.Penalty(r);
      st->r[v] = soft_.Penalty(r);
      (*meaning)[*row] = MeaningOfSoftSlack(r);
      st->D(*row, v) = 1.0;
      st->d[(*row)++] = 0.0;
      const std::vector<int>& states = soft_.States(r);
      double gradient[2];
      soft_.Gradient(r, next, gradient);
      Eigen::Matrix<double, 1, kNx> g = Eigen::Matrix<double, 1, kNx>::Zero();
      for (size_t a = 0; a < states.size(); ++a) g[states[a]] = gradient[a];
      (*meaning)[*row] = MeaningOfSoftRow(r);
      st->C.row(*row).template head<kNx>() = g * J.template leftCols<kNx>();
      st->D.row(*row).template head<kNu>() = g * J.template rightCols<kNu>();
      st->D(*row, v) = 1.0;
      st->d[(*row)++] = -(soft_.Value(r, next, par_.x0) + g.dot(st->b.template head<kNx>()));
    }
  }

  // What a row of the SQP's QP constrains, the same at every stage (LinearizedQp writes one per
  // row, in qp_row_meanings_): a state's lower or upper bound, an input's, an obstacle slack's
  // s >= 0 or its obstacle row (slot j, ball b: s = j balls + b), a soft state row's slack or the
  // row itself. The rows present differ by stage (none of the state bounds at stage 0, only
  // those at stage p) and with the enabled obstacle slots, which change between periods: the
  // next QP's start finds a row's slack and multiplier by its meaning, not by its position.
  static int MeaningOfStateBound(int i, bool upper) { return (upper ? kNx : 0) + i; }
  static int MeaningOfInputBound(int i, bool upper) { return 2 * kNx + (upper ? kNu : 0) + i; }
  int MeaningOfObstacleSlack(int s) const { return 2 * kNb + s; }
  int MeaningOfObstacle(int s) const { return 2 * kNb + rows_per_stage_ + s; }
  int MeaningOfSoftSlack(int r) const { return 2 * kNb + 2 * rows_per_stage_ + r; }
  int MeaningOfSoftRow(int r) const { return 2 * kNb + 2 * rows_per_stage_ + soft_.size() + r; }
  int Meanings() const { return 2 * kNb + 2 * rows_per_stage_ + 2 * soft_.size(); }
  // The obstacle slot of an obstacle slack's or obstacle row's meaning, -1 for other rows.
  int SlotOf(int meaning) const {
    const int s = meaning - 2 * kNb;
    if (s < 0 || s >= 2 * rows_per_stage_) return -1;
    return (s % rows_per_stage_) / balls_;
  }

  // Keeps a converged QP's slacks and multipliers, each stage's rows indexed by meaning, for the
  // next QP's start; anything else leaves the next QP to the cold start (an inexact step's
  // multipliers are not converged, see SqpStep).
  void KeepQpRows(const QpResult& r) {
    qp_rows_.valid = r.ok();
    if (!qp_rows_.valid) return;
    const int meanings = Meanings();
    qp_rows_.row.assign((p_ + 1) * meanings, -1);
    qp_rows_.slack = r.slack;
    qp_rows_.lambda = r.solution.lambda;
    for (int k = 0; k <= p_; ++k) {
      const std::vector<int>& meaning = qp_row_meanings_[k];
      for (int i = 0; i < static_cast<int>(meaning.size()); ++i) {
        qp_rows_.row[k * meanings + meaning[i]] = i;
      }
    }
    qp_rows_.slot_ids = par_.slot_ids;
  }

  // The start of `qp` from the kept QP: each row's slack and multiplier from the kept QP's row
  // of the same meaning at the same stage (obstacle rows only while their slot holds the same
  // obstacle; rows without one start at zero, which the solver's safeguard lifts), the steps at
  // zero. Not shifted one stage with the NLP's variables: on the QPs of mpc_bench's closed loops
  // (bench/qp_bench, warm) the stage-aligned start took 8.2 / 10.2 / 4.8 interior-point
  // iterations per horizontal / 3-D / 6-DOF QP, the shifted one 11.6 / 11.8 / 5.1 and the cold
  // start 11.3 / 10.7 / 8.7: under one SQP step per period the rows' activity follows the stage
  // of the horizon (the turn begins at its first stages in every plan) more than the time.
  const QpStart& QpStartFromLastSolution(const OcpQp& qp) {
    const int meanings = Meanings();
    QpStart& start = qp_start_;
    start.slack.resize(p_ + 1);
    start.lambda.resize(p_ + 1);
    auto same_slot = [&](int j) {
      return j < static_cast<int>(par_.slot_ids.size()) &&
             j < static_cast<int>(qp_rows_.slot_ids.size()) &&
             par_.slot_ids[j] == qp_rows_.slot_ids[j];
    };
    for (int k = 0; k <= p_; ++k) {
      const OcpQpStage& st = qp.stages[k];
      start.slack[k].setZero(st.rows());
      start.lambda[k].setZero(st.rows());
      const std::vector<int>& meaning = qp_row_meanings_[k];
      for (int i = 0; i < st.rows(); ++i) {
        const int m = meaning[i];
        const int slot = SlotOf(m);
        if (slot >= 0 && !same_slot(slot)) continue;
        const int from = qp_rows_.row[k * meanings + m];
        if (from < 0) continue;
        start.slack[k][i] = qp_rows_.slack[k][from];
        start.lambda[k][i] = qp_rows_.lambda[k][from];
      }
    }
    return start;
  }

  void SetInitialState() {
    for (int i = 0; i < kNx; ++i) z_[X(0) + i] = par_.x0[i];
  }

  // Re-runs the model from the measured x_0 under the shifted inputs, so the warm start
  // satisfies the dynamics (kept strictly inside the state bounds where they bind).
  void ResimulateStates() {
    for (int k = 0; k < p_; ++k) {
      model_.Step(&z_[X(k)], &z_[U(k)], &z_[X(k + 1)]);
      for (int i = 0; i < kNx; ++i) {
        double& v = z_[X(k + 1) + i];
        v = std::clamp(v, StateLower(i), StateUpper(i));
      }
    }
  }

  void Rollout() {
    std::fill(z_.begin(), z_.end(), 0.0);
    std::fill(zl_.begin(), zl_.end(), 0.0);
    std::fill(zu_.begin(), zu_.end(), 0.0);
    std::fill(lambda_.begin(), lambda_.end(), 0.0);
    SetInitialState();
    for (int k = 0; k < p_; ++k) {
      for (int i = 0; i < kNu; ++i) {
        z_[U(k) + i] = std::clamp(par_.u_prev[i], config_.input_min[i], config_.input_max[i]);
      }
      model_.Step(&z_[X(k)], &z_[U(k)], &z_[X(k + 1)]);
      for (int i = 0; i < kNx; ++i) {
        double& v = z_[X(k + 1) + i];
        v = std::clamp(v, hard_min_[i], hard_max_[i]);
      }
    }
    for (int k = 1; k <= p_; ++k) {
      for (int j = 0; j < config_.obstacle_slots; ++j) {
        for (int b = 0; b < balls_; ++b) {
          double h = 0.0;
          if (Enabled(j)) {
            h = H(&z_[X(k)], k, j, b) - (1.0 - config_.cbf_gamma) * H(&z_[X(k - 1)], k - 1, j, b);
          }
          z_[Slack(k, j, b)] = std::max(0.0, -h);
        }
      }
      for (int r = 0; r < soft_.size(); ++r) {
        z_[SoftSlack(k, r)] = std::max(0.0, -soft_.Value(r, &z_[X(k)], par_.x0));
      }
    }
  }

  // Copies the stored solution shifted by `steps` stages (the tail repeats the last stage).
  void ShiftFromSolution(int steps) {
    for (int k = 0; k <= p_; ++k) {
      const int src = std::min(k + steps, p_);
      for (int i = 0; i < kNx; ++i) CopyVar(X(src) + i, X(k) + i);
      if (k < p_) {
        const int srcu = std::min(k + steps, p_ - 1);
        for (int i = 0; i < kNu; ++i) CopyVar(U(srcu) + i, U(k) + i);
      }
    }
    for (int k = 0; k < p_; ++k) {
      const int src = std::min(k + steps, p_ - 1);
      for (int i = 0; i < kNx; ++i) lambda_[k * kNx + i] = sol_lambda_[src * kNx + i];
    }
    for (int k = 1; k <= p_; ++k) {
      const int src = std::min(k + steps, p_);
      for (int j = 0; j < config_.obstacle_slots; ++j) {
        const bool same = j < static_cast<int>(par_.slot_ids.size()) &&
                          j < static_cast<int>(sol_slot_ids_.size()) &&
                          par_.slot_ids[j] == sol_slot_ids_[j];
        for (int b = 0; b < balls_; ++b) {
          lambda_[ObsRow(k, j, b)] = same ? sol_lambda_[ObsRow(src, j, b)] : 0.0;
          if (same) {
            CopyVar(Slack(src, j, b), Slack(k, j, b));
          } else {
            z_[Slack(k, j, b)] = 0.0;
            zl_[Slack(k, j, b)] = 1.0;
            zu_[Slack(k, j, b)] = 0.0;
          }
        }
      }
      for (int r = 0; r < soft_.size(); ++r) {
        lambda_[SoftRow(k, r)] = sol_lambda_[SoftRow(src, r)];
        CopyVar(SoftSlack(src, r), SoftSlack(k, r));
      }
    }
  }
  void CopyVar(int from, int to) {
    z_[to] = sol_[from];
    zl_[to] = sol_zl_[from];
    zu_[to] = sol_zu_[from];
  }

  Model model_;
  MpcConfig config_;
  SoftStateRows soft_;
  Eigen::Matrix<double, kNx, 1> hard_min_, hard_max_;  // the state bounds held as bounds
  MpcParameters par_;
  int p_ = 0, balls_ = 0, rows_per_stage_ = 0, n_ = 0, m_ = 0;
  std::vector<int> pose_vars_;
  std::vector<double> z_, zl_, zu_, lambda_;                // next starting point
  std::vector<double> sol_, sol_zl_, sol_zu_, sol_lambda_;  // last successful solution
  std::vector<int> sol_slot_ids_;
  OcpQp linearized_qp_;                            // the last SQP step's QP (LinearizedQp)
  std::vector<std::vector<int>> qp_row_meanings_;  // of linearized_qp_'s rows, per stage
  // The last converged QP's slacks and multipliers (KeepQpRows): row[k * Meanings() + meaning]
  // is the row of that meaning at stage k, -1 when the stage has none.
  struct QpRows {
    bool valid = false;
    std::vector<int> row;
    std::vector<Eigen::VectorXd> slack, lambda;
    std::vector<int> slot_ids;
  } qp_rows_;
  QpStart qp_start_;  // the storage of QpStartFromLastSolution
  // The callbacks' per-point cache (UsePoint).
  std::vector<double> cached_point_;  // empty: nothing cached
  bool steps_ready_ = false;
  std::vector<StepDerivatives> steps_;
  std::vector<Jet2<5>> obstacle_jets_;  // [stage 0..p][slot][ball]
  std::vector<std::uint8_t> obstacle_jet_ready_;
  bool has_solution_ = false;
  bool last_ok_ = false;
  bool last_inexact_ = false;
  Ipopt::SolverReturn last_status_ = Ipopt::INTERNAL_ERROR;
};

}  // namespace auvsim
