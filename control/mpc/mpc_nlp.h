#pragma once
// The MPC optimal-control problem as an Ipopt TNLP, multiple shooting:
//   variables  z = [x_0 u_0 x_1 u_1 ... x_{p-1} u_{p-1} x_p s]   (x_0 fixed by its bounds)
//   minimize   sum_{k=1..p} (x_k - r_k)' Q (x_k - r_k) + sum_{k=0..p-1} u_k' R u_k
//              + (u_k - u_{k-1})' S (u_k - u_{k-1}) + rho sum (s + s^2)          (eq. 46)
//   subject to x_{k+1} = f(x_k, u_k)                                           (eq. 24, 38)
//              state and input bounds                                          (eq. 43)
//              h(x_k) - (1 - gamma) h(x_{k-1}) + s >= 0, s >= 0 per stage, obstacle slot and
//              hull ball (eq. 44-45 for gamma = 1; a discrete-time CBF for gamma < 1)
// Exact first and second derivatives from forward jets (control/models/jet.h): the dynamics
// Hessian is taken over the model's nonlinear variables only (positions enter linearly).

#include <IpTNLP.hpp>

#include <Eigen/Core>
#include <vector>

#include "control/mpc/mpc_problem.h"

namespace auvsim {

class MpcNlpBase : public Ipopt::TNLP {
 public:
  virtual int StateSize() const = 0;
  virtual int InputSize() const = 0;
  virtual void SetParameters(const MpcParameters& parameters) = 0;
  // Sets the initial guess. With a previous solution and steps >= 1, that solution shifted by
  // `steps` stages (primal and multipliers) and returns true; otherwise a rollout of the model
  // from x0 under the previous input, and returns false (cold start).
  virtual bool PrepareStart(int steps) = 0;
  virtual bool HasSolution() const = 0;
  virtual bool LastSolveSucceeded() const = 0;
  // Stopped by the iteration/time limit at a constraint-satisfying iterate (stored as the plan).
  virtual bool LastSolveInexact() const = 0;
  virtual Ipopt::SolverReturn LastStatus() const = 0;
  // The last successful solution's input / state at stage k (clamped to the horizon).
  virtual Eigen::VectorXd SolutionInput(int k) const = 0;
  virtual Eigen::VectorXd SolutionState(int k) const = 0;
  virtual double MaxSlack() const = 0;
  // d f(x, u) / d x of the prediction model (nx x nx), e.g. for covariance propagation.
  virtual Eigen::MatrixXd StateJacobian(const Eigen::VectorXd& x,
                                        const Eigen::VectorXd& u) const = 0;
  virtual void ForgetSolution() = 0;
};

}  // namespace auvsim
