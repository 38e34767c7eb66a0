#pragma once
// One IpoptApplication (initialized once) driving one MPC problem, with the warm-start recipe
// of docs/references.md#ipopt-warm-start: previous primal and multipliers shifted one stage,
// warm_start_init_point, mu_init 1e-6 and acceptable_iter 1 on warm starts, neg_curv_test_tol;
// after the first solve, Ipopt's objects and MUMPS' symbolic factorization are reused.
// MUMPS (Ipopt 3.11) is not thread-safe: never run two solves at once in a process.

#include <IpIpoptApplication.hpp>

#include <string>

#include "control/mpc/mpc_nlp.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

struct SolveOutcome {
  bool ok = false;
  bool inexact = false;  // not converged, but a feasible iterate within the limits was kept
  bool warm = false;
  int iterations = 0;
  double wall_ms = 0.0;
  std::string status;  // Ipopt's return status, for logs
  // Where the wall time went: our TNLP callbacks, the linear solver (MUMPS: scaling, symbolic
  // and numeric factorization, back solves, from Ipopt's timing statistics); the rest of
  // wall_ms is Ipopt itself.
  CallbackTimes callbacks;
  double linear_solver_ms = 0.0;
  // sqp_rti instead: building the QPs and solving them (SqpStepOutcome); the rest of wall_ms is
  // the step's own bookkeeping.
  double linearize_ms = 0.0, qp_ms = 0.0;
};

class MpcSolver {
 public:
  // `kind` kSqpRti: one SQP step per Solve on the structured QP solver (control/qp), warm; up
  // to kColdSqpSteps steps from a cold start. Ipopt is then only kept for its options.
  MpcSolver(Ipopt::SmartPtr<MpcNlpBase> nlp, const IpoptSpec& options,
            MpcSolverKind kind = MpcSolverKind::kIpopt);
  // `steps_since_solution`: control steps since the stored solution was computed (1 normally).
  SolveOutcome Solve(const MpcParameters& parameters, int steps_since_solution);
  MpcNlpBase& nlp() { return *nlp_; }
  const MpcNlpBase& nlp() const { return *nlp_; }
  Ipopt::IpoptApplication& app() { return *app_; }

 private:
  static constexpr int kColdSqpSteps = 20;
  static constexpr double kColdSqpStepTolerance = 1e-6;
  SolveOutcome SolveIpopt(const MpcParameters& parameters, int steps_since_solution);
  SolveOutcome SolveSqp(bool warm);
  Ipopt::ApplicationReturnStatus Optimize();

  MpcSolverKind kind_;
  RiccatiIpm qp_solver_;
  Ipopt::SmartPtr<MpcNlpBase> nlp_;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  double max_cpu_time_s_;         // per solve
  bool structure_built_ = false;  // an OptimizeTNLP built Ipopt's objects for nlp_
};

}  // namespace auvsim
