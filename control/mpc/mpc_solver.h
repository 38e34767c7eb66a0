#pragma once
// One IpoptApplication (initialized once) driving one MPC problem, with the warm-start recipe
// of docs/references.md#ipopt-warm-start: previous primal and multipliers shifted one stage,
// warm_start_init_point, small mu_init, neg_curv_test_tol. MUMPS (Ipopt 3.11) is not
// thread-safe: never run two solves at once in a process.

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
};

class MpcSolver {
 public:
  MpcSolver(Ipopt::SmartPtr<MpcNlpBase> nlp, const IpoptSpec& options);
  // `steps_since_solution`: control steps since the stored solution was computed (1 normally).
  SolveOutcome Solve(const MpcParameters& parameters, int steps_since_solution);
  MpcNlpBase& nlp() { return *nlp_; }
  const MpcNlpBase& nlp() const { return *nlp_; }
  Ipopt::IpoptApplication& app() { return *app_; }

 private:
  Ipopt::SmartPtr<MpcNlpBase> nlp_;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
};

}  // namespace auvsim
