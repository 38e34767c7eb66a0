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
#include <vector>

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
  // The safeguard of a warm start (QpStart), relative to the cold start's duality measure (the
  // data's scale): every row's slack is raised to at least sqrt(warm_start_mu) and every
  // multiplier so that its product with the slack is at least warm_start_mu times the scale. A
  // start from a converged neighbouring QP has products near the tolerance, its active slacks and
  // inactive multipliers near zero: as they are, the first steps would be cut short at the
  // fraction to the boundary. 1e-5 took the fewest iterations on the MPC's recorded QPs of 1e-3,
  // 1e-4, 1e-5, 1e-6 and 1e-8 (bench/qp_bench: within 0.4 iterations of each other from 1e-4 on).
  double warm_start_mu = 1e-5;
  // Decide convexity on the cost alone before iterating (see RiccatiIpm::Solve): one more
  // Riccati factorization per solve, a sixth of the 6-DOF MPC QP's factorizations. A caller
  // whose QPs are convex by construction may skip it; a reduced Hessian that is not positive
  // definite at an iteration is still reported as kNotConvex, but a concave cost the barrier
  // weights make up for is then solved as if it were convex.
  bool check_convexity = true;
};

// A start for the interior point, e.g. a neighbouring QP's solution (the previous control
// period's): per stage the inputs (none: zero, as the cold start; the states are rolled out from
// x0 under them) and per inequality row its slack and multiplier. Each slack is taken at least at
// its row's value at the start point and both are raised to the safeguard
// (RiccatiIpmOptions::warm_start_mu), zero or negative ones included. Sizes that do not match the
// QP or non-finite entries reject the start: the solve runs from the cold start and says so in
// QpResult::warm_start.
struct QpStart {
  std::vector<Eigen::VectorXd> u;       // stages 0..N (u_N empty), or none
  std::vector<Eigen::VectorXd> slack;   // stages 0..N, one per row
  std::vector<Eigen::VectorXd> lambda;  // stages 0..N, one per row
};

struct QpResult {
  QpStatus status = QpStatus::kInvalidInput;
  int iterations = 0;
  int eliminated_slacks = 0;        // slack inputs kept out of the Riccati recursion, all stages
  bool fixed_size_kernels = false;  // the recursion ran on compile-time sized blocks
  OcpQpIterate solution;
  std::vector<Eigen::VectorXd> slack;  // the inequality slacks of `solution`, stages 0..N
  KktResiduals residuals;
  // How a given QpStart went: empty when it was used and the warm solve converged (or none was
  // given); otherwise why it was rejected, or that the warm solve failed and the result is the
  // cold start's (`iterations` counts both solves then).
  std::string warm_start;
  bool warm_started = false;  // the result comes from the given start
  std::string message;        // for logs: what failed and where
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
  // (its own Riccati recursion, without the inequality rows) is reported before iterating
  // (unless RiccatiIpmOptions::check_convexity is off).
  // The iterations allocate nothing: their storage is sized by the first QP of a shape and
  // reused by the next solves (an MPC solves one QP of the same shape per control period), so
  // one solver must not run two solves at once. Virtual so that a caller can observe the QPs
  // another component solves with it (bench/qp_bench records the controller's).
  // With a start (may be null): from it, safeguarded (see QpStart); a warm solve that ends in
  // anything but kSolved, kNotConvex or kInvalidInput is repeated from the cold start.
  QpResult Solve(const OcpQp& qp) const { return Solve(qp, nullptr); }
  virtual QpResult Solve(const OcpQp& qp, const QpStart* start) const;
  const RiccatiIpmOptions& options() const { return options_; }

 private:
  RiccatiIpmOptions options_;
  mutable std::unique_ptr<RiccatiIpmWorkspace> workspace_;
};

}  // namespace auvsim
