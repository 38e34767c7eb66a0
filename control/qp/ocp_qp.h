#pragma once
// A stage-structured (optimal-control) QP, the subproblem of one multiple-shooting SQP step:
//   minimize   sum_{k=0..N} 0.5 x_k' Q_k x_k + u_k' S_k x_k + 0.5 u_k' R_k u_k + q_k' x_k + r_k'
//   u_k subject to x_0 = x0 (fixed)
//              x_{k+1} = A_k x_k + B_k u_k + b_k                     k = 0..N-1
//              C_k x_k + D_k u_k >= d_k                               k = 0..N
// Stage N has no input (u_N empty). Input sizes may differ per stage (soft-constraint slacks are
// inputs that do not enter the dynamics); state sizes are the same at every stage. Box bounds
// are rows of C/D with one entry. Multipliers follow the Lagrangian
//   L = cost + sum_k pi_{k+1}' (A_k x_k + B_k u_k + b_k - x_{k+1}) - sum_k lambda_k' (C x + D u -
//   d).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace auvsim {

struct OcpQpStage {
  Eigen::MatrixXd A, B;  // absent (0 x 0) at stage N
  Eigen::VectorXd b;
  Eigen::MatrixXd Q, S, R;
  Eigen::VectorXd q, r;
  Eigen::MatrixXd C, D;  // rows x nx and rows x nu
  Eigen::VectorXd d;

  int nx() const { return static_cast<int>(Q.rows()); }
  int nu() const { return static_cast<int>(R.rows()); }
  int rows() const { return static_cast<int>(d.size()); }
  // Zero-filled stage of the given sizes; `last` leaves out the dynamics.
  static OcpQpStage Zero(int nx, int nu, int rows, bool last);
  // This stage zero-filled at the given sizes, in place: no allocation when they are its own.
  void SetZero(int nx, int nu, int rows, bool last);
};

struct OcpQp {
  Eigen::VectorXd x0;
  std::vector<OcpQpStage> stages;  // N + 1 stages
  int horizon() const { return static_cast<int>(stages.size()) - 1; }
};

struct OcpQpIterate {
  std::vector<Eigen::VectorXd> x, u;    // stages 0..N (u_N empty)
  std::vector<Eigen::VectorXd> pi;      // pi[k] for the dynamics into x_k, k = 1..N (pi[0] unused)
  std::vector<Eigen::VectorXd> lambda;  // inequality multipliers, stages 0..N
};

// The first-order optimality residuals of (x, u, pi, lambda), infinity norms.
struct KktResiduals {
  double stationarity = 0.0;     // gradient of the Lagrangian over x_1..x_N and u_0..u_{N-1}
  double dynamics = 0.0;         // A x + B u + b - x_next, and x_0 - x0
  double inequality = 0.0;       // violation of C x + D u >= d
  double dual = 0.0;             // violation of lambda >= 0
  double complementarity = 0.0;  // max |lambda_i (C x + D u - d)_i|
  double Max() const;
};

KktResiduals ComputeKktResiduals(const OcpQp& qp, const OcpQpIterate& w);

// Empty when the QP is well formed: sizes consistent across stages and all data finite.
// Otherwise says which stage and which block is wrong.
std::string ValidateOcpQp(const OcpQp& qp);

}  // namespace auvsim
