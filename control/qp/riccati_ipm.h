#pragma once
// A primal-dual interior-point solver (Mehrotra predictor-corrector) for the stage-structured QP
// of ocp_qp.h. Each Newton system is solved by a Riccati recursion over the horizon, so one
// iteration costs O(N (nx + nu)^3) instead of the O((N (nx + nu))^3) of a dense KKT solve; the
// predictor and the corrector share the recursion's factorizations. The inequality slacks and
// multipliers are eliminated stage by stage before the recursion (they only reweight each
// stage's Hessian and gradient). The approach follows HPIPM's (Frison and Diehl 2020, see
// docs/references.md#structured-qp), written from the equations, not from its code.
//
// Status reports, never NaN: the returned iterate is the last finite one, and a failure says why.

#include <string>

#include "control/qp/ocp_qp.h"

namespace auvsim {

enum class QpStatus {
  kSolved,
  kMaxIterations,   // not converged within max_iterations
  kInfeasible,      // the duals diverge while the primal residual stays: no feasible point
  kNotConvex,       // a reduced Hessian of the Riccati recursion is not positive definite
  kNumericalError,  // a Newton direction came out non-finite
  kInvalidInput,    // sizes or non-finite data (see QpResult::message)
};

const char* QpStatusName(QpStatus status);

struct RiccatiIpmOptions {
  int max_iterations = 50;
  // On the KKT residuals (infinity norms; stationarity and dynamics relative to the largest cost
  // entry) and the duality measure. Near 1e-10 the barrier weights make the recursion lose the
  // last digits of stationarity, and pushing mu further only amplifies that.
  double tolerance = 1e-9;
};

struct QpResult {
  QpStatus status = QpStatus::kInvalidInput;
  int iterations = 0;
  OcpQpIterate solution;
  KktResiduals residuals;
  std::string message;  // for logs: what failed and where
  bool ok() const { return status == QpStatus::kSolved; }
};

class RiccatiIpm {
 public:
  explicit RiccatiIpm(RiccatiIpmOptions options = {}) : options_(options) {}
  // Cold start: inputs zero, states rolled out, slacks at the rows' values (at least one) and
  // multipliers at the data's scale over the slack. A cost that is not convex on the dynamics
  // (its own Riccati recursion, without the inequality rows) is reported before iterating.
  QpResult Solve(const OcpQp& qp) const;

 private:
  RiccatiIpmOptions options_;
};

}  // namespace auvsim
