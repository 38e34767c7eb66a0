#pragma once
// A primal-dual interior-point solver (Mehrotra predictor-corrector) for the stage-structured QP
// of ocp_qp.h. Each Newton system is solved by a Riccati recursion over the horizon, so one
// iteration costs O(N (nx + nu)^3) instead of the O((N (nx + nu))^3) of a dense KKT solve; the
// predictor and the corrector share the recursion's factorizations. The inequality slacks and
// multipliers are eliminated stage by stage before the recursion (they only reweight each
// stage's Hessian and gradient). Slack inputs (diagonal cost, outside the dynamics, each in rows
// of its own, at most one of them shared with the states or other inputs: the row it softens)
// are eliminated the same way, so the recursion runs over the remaining inputs only (the
// horizontal MPC's 2 controls instead of 5 inputs with its 3 obstacle slacks). The approach follows
// HPIPM's (Frison and Diehl 2020, see docs/references.md#structured-qp), written from the
// equations, not from its code.
//
// Status reports, never NaN: the returned iterate is the last finite one, and a failure says why.

#include <array>
#include <memory>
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

// Block sizes of the Riccati recursion: the QP's state size and the inputs each dynamics stage
// keeps after the slack elimination.
struct RiccatiBlockSizes {
  int states = 0, inputs = 0;
};

// The block sizes whose recursion runs on compile-time sized Eigen blocks (dispatched once per
// solve; the same arithmetic, unrolled, without the run-time kernels' set-up per product): the
// MPC's QPs of the horizontal model (6 states and the 2 previous inputs; 2 inputs), the 3-D
// model (10 + 3; 3) and the 6-DOF tracking model (12 + 6; 6). Any other size, or stages keeping
// different numbers of inputs, runs on run-time sized blocks.
inline constexpr std::array<RiccatiBlockSizes, 3> kFixedRiccatiSizes = {{{8, 2}, {13, 3}, {18, 6}}};

struct RiccatiIpmOptions {
  int max_iterations = 50;
  // On the KKT residuals (infinity norms; stationarity and dynamics relative to the largest cost
  // entry) and the duality measure. Near 1e-10 the barrier weights make the recursion lose the
  // last digits of stationarity, and pushing mu further only amplifies that.
  double tolerance = 1e-9;
  // Eliminate slack inputs from the Riccati recursion (see above); false runs it over every input
  // (the same QP, the same iterates up to rounding: the reference of the tests).
  bool eliminate_slacks = true;
  // Use the compile-time sized kernels for the sizes of kFixedRiccatiSizes; false runs every
  // size on run-time sized blocks (the same iterates up to rounding: the reference of the tests).
  bool fixed_size_kernels = true;
};

struct QpResult {
  QpStatus status = QpStatus::kInvalidInput;
  int iterations = 0;
  int eliminated_slacks = 0;        // slack inputs kept out of the Riccati recursion, all stages
  bool fixed_size_kernels = false;  // the recursion ran on compile-time sized blocks
  OcpQpIterate solution;
  KktResiduals residuals;
  std::string message;  // for logs: what failed and where
  bool ok() const { return status == QpStatus::kSolved; }
};

// The storage of a solve (riccati_ipm.cc), kept by the solver between solves.
struct RiccatiIpmWorkspace;

class RiccatiIpm {
 public:
  explicit RiccatiIpm(RiccatiIpmOptions options = {});
  // Copies share the options, not the workspace.
  RiccatiIpm(const RiccatiIpm& other);
  RiccatiIpm& operator=(const RiccatiIpm& other);
  virtual ~RiccatiIpm();
  // Cold start: inputs zero, states rolled out, slacks at the rows' values (at least one) and
  // multipliers at the data's scale over the slack. A cost that is not convex on the dynamics
  // (its own Riccati recursion, without the inequality rows) is reported before iterating.
  // The iterations allocate nothing: their storage is sized by the first QP of a shape and
  // reused by the next solves (an MPC solves one QP of the same shape per control period), so
  // one solver must not run two solves at once. Virtual so that a caller can observe the QPs
  // another component solves with it (bench/qp_bench records the controller's).
  virtual QpResult Solve(const OcpQp& qp) const;
  const RiccatiIpmOptions& options() const { return options_; }

 private:
  RiccatiIpmOptions options_;
  mutable std::unique_ptr<RiccatiIpmWorkspace> workspace_;
};

}  // namespace auvsim
