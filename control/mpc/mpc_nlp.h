#pragma once
// The MPC optimal-control problem as an Ipopt TNLP, multiple shooting:
//   variables  z = [x_0 u_0 x_1 u_1 ... x_{p-1} u_{p-1} x_p s s_x]   (x_0 fixed by its bounds;
//              s obstacle slacks, s_x slacks of the soft state rows)
//   minimize   sum_{k=1..p} (x_k - r_k)' Q (x_k - r_k) + sum_{k=0..p-1} u_k' R u_k
//              + (u_k - u_{k-1})' S (u_k - u_{k-1}) + rho sum (s + s^2)          (eq. 46)
//              + sum rho_x (s_x + s_x^2)
//   subject to x_{k+1} = f(x_k, u_k)                                           (eq. 24, 38)
//              state and input bounds                                          (eq. 43)
//              (state bounds hard, or soft rows c(x) + s_x >= 0 as the seabed half-space:
//              soft_state_rows.h)
//              h(x_k) - (1 - gamma) h(x_{k-1}) + s >= 0, s >= 0 per stage, obstacle slot and
//              hull ball (eq. 44-45 for gamma = 1; a discrete-time CBF for gamma < 1)
// Exact first and second derivatives from forward jets (control/models/jet.h): the dynamics
// Hessian is taken over the model's nonlinear variables only (positions enter linearly).

#include <IpTNLP.hpp>

#include <Eigen/Core>
#include <chrono>
#include <string>
#include <vector>

#include "control/mpc/mpc_problem.h"
#include "control/qp/riccati_ipm.h"

namespace auvsim {

// Wall time (ms) spent in the TNLP's own callbacks, accumulated over solves: the profile's
// "our callbacks" share (bench/mpc_bench --profile).
struct CallbackTimes {
  double f = 0.0, grad_f = 0.0, g = 0.0, jac_g = 0.0, h = 0.0;
  double total() const { return f + grad_f + g + jac_g + h; }
  CallbackTimes& operator+=(const CallbackTimes& o) {
    f += o.f;
    grad_f += o.grad_f;
    g += o.g;
    jac_g += o.jac_g;
    h += o.h;
    return *this;
  }
  friend CallbackTimes operator-(const CallbackTimes& a, const CallbackTimes& b) {
    return {a.f - b.f, a.grad_f - b.grad_f, a.g - b.g, a.jac_g - b.jac_g, a.h - b.h};
  }
};

// Adds the lifetime of the scope to one CallbackTimes field.
class ScopedCallbackTimer {
 public:
  explicit ScopedCallbackTimer(double* sink_ms)
      : sink_ms_(sink_ms), start_(std::chrono::steady_clock::now()) {}
  ~ScopedCallbackTimer() {
    *sink_ms_ +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
            .count();
  }
  ScopedCallbackTimer(const ScopedCallbackTimer&) = delete;
  ScopedCallbackTimer& operator=(const ScopedCallbackTimer&) = delete;

 private:
  double* sink_ms_;
  std::chrono::steady_clock::time_point start_;
};

// The largest slack of the soft state rows (control/mpc/soft_state_rows.h) over a plan.
struct StateSlack {
  double bounds = 0.0;  // soft state bounds (state units)
  double seabed = 0.0;  // seabed half-space (m)
};

// One SQP step on the multiple-shooting problem (see MpcNlpBase::SqpStep).
struct SqpStepOutcome {
  bool ok = false;       // the QP converged: the full step was taken
  bool inexact = false;  // the QP stopped at its iteration limit at a feasible step, taken
  int qp_iterations = 0;
  double step_norm = 0.0;  // infinity norm of the primal step
  std::string status;      // the QP solver's status and message, for logs
  // Where the step's time went (ms): building the QP (the dynamics' and obstacles' derivatives
  // at the point, LinearizedQp) and solving it (its start and the interior point).
  double linearize_ms = 0.0, qp_ms = 0.0;
};

class MpcNlpBase : public Ipopt::TNLP {
 public:
  virtual int StateSize() const = 0;
  virtual int InputSize() const = 0;
  virtual void SetParameters(const MpcParameters& parameters) = 0;
  // Sets the initial guess. With a previous solution and steps >= 1, that solution shifted by
  // `steps` stages (primal and multipliers) and returns true; otherwise a rollout of the model
  // from x0 under the previous input, and returns false (cold start).
  // `resimulate`: re-run the model from x0 under the shifted inputs (Ipopt: a start that meets
  // the dynamics); false keeps the shifted states, whose defects the next SQP step closes (the
  // real-time iteration's multiple-shooting warm start).
  virtual bool PrepareStart(int steps, bool resimulate = true) = 0;
  virtual bool HasSolution() const = 0;
  virtual bool LastSolveSucceeded() const = 0;
  // Stopped by the iteration/time limit at a constraint-satisfying iterate (stored as the plan).
  virtual bool LastSolveInexact() const = 0;
  virtual Ipopt::SolverReturn LastStatus() const = 0;
  // The last successful solution's input / state at stage k (clamped to the horizon).
  virtual Eigen::VectorXd SolutionInput(int k) const = 0;
  virtual Eigen::VectorXd SolutionState(int k) const = 0;
  virtual double MaxSlack() const = 0;  // obstacle rows
  virtual StateSlack MaxStateSlack() const = 0;
  // d f(x, u) / d x of the prediction model (nx x nx), e.g. for covariance propagation.
  virtual Eigen::MatrixXd StateJacobian(const Eigen::VectorXd& x,
                                        const Eigen::VectorXd& u) const = 0;
  virtual void ForgetSolution() = 0;
  // One SQP step from the current starting point (PrepareStart, or the previous SqpStep): the
  // dynamics and the obstacle constraints linearized there, the quadratic cost exact plus the
  // convex part of the dynamics' curvature under the previous step's multipliers (none on a
  // cold start; the obstacle rows' curvature is left out), solved by the structured QP solver,
  // full step. On success the result is the stored solution and the next step's linearization
  // point and multipliers. A QP stopped by its iteration limit at an iterate that satisfies the
  // linearized constraints is taken too (`inexact`, LastSolveInexact), without its multipliers;
  // any other QP failure changes nothing.
  virtual SqpStepOutcome SqpStep(const RiccatiIpm& qp_solver) = 0;
  const CallbackTimes& callback_times() const { return callback_times_; }

 protected:
  CallbackTimes callback_times_;
};

}  // namespace auvsim
