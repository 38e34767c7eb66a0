#include "control/mpc/mpc_solver.h"

#include <IpIpoptData.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTimingStatistics.hpp>

#include <chrono>
#include <stdexcept>

namespace auvsim {
namespace {

const char* StatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "solve succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "solved to acceptable level";
    case Ipopt::Infeasible_Problem_Detected:
      return "infeasible problem detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "search direction too small";
    case Ipopt::Diverging_Iterates:
      return "diverging iterates";
    case Ipopt::User_Requested_Stop:
      return "user requested stop";
    case Ipopt::Feasible_Point_Found:
      return "feasible point found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "maximum iterations exceeded";
    case Ipopt::Restoration_Failed:
      return "restoration failed";
    case Ipopt::Error_In_Step_Computation:
      return "error in step computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "maximum CPU time exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "not enough degrees of freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "invalid problem definition";
    case Ipopt::Invalid_Option:
      return "invalid option";
    case Ipopt::Invalid_Number_Detected:
      return "invalid number detected";
    default:
      return "internal error";
  }
}

// MUMPS' share of the last solve (ms). Ipopt builds a fresh IpoptData, and with it fresh timing
// statistics, for every OptimizeTNLP call.
double LinearSolverMs(Ipopt::IpoptApplication& app) {
  Ipopt::SmartPtr<Ipopt::IpoptData> data = app.IpoptDataObject();
  if (!IsValid(data)) return 0.0;
  Ipopt::TimingStatistics& t = data->TimingStats();
  return 1e3 * (t.LinearSystemScaling().TotalWallclockTime() +
                t.LinearSystemSymbolicFactorization().TotalWallclockTime() +
                t.LinearSystemFactorization().TotalWallclockTime() +
                t.LinearSystemBackSolve().TotalWallclockTime());
}

}  // namespace

MpcSolver::MpcSolver(Ipopt::SmartPtr<MpcNlpBase> nlp, const IpoptSpec& o, MpcSolverKind kind)
    : kind_(kind),
      qp_solver_(RiccatiIpmOptions{50, 1e-8}),
      nlp_(nlp),
      app_(IpoptApplicationFactory()) {
  Ipopt::OptionsList& opt = *app_->Options();
  opt.SetStringValue("sb", "yes");
  opt.SetIntegerValue("print_level", o.print_level);
  opt.SetStringValue("hessian_approximation", "exact");
  opt.SetNumericValue("tol", o.tol);
  opt.SetNumericValue("acceptable_tol", o.acceptable_tol);
  opt.SetIntegerValue("max_iter", o.max_iter);
  opt.SetNumericValue("max_cpu_time", o.max_cpu_time);
  opt.SetNumericValue("neg_curv_test_tol", 1e-11);
  opt.SetIntegerValue("mumps_mem_percent", 5);
  opt.SetNumericValue("warm_start_bound_push", 1e-6);
  opt.SetNumericValue("warm_start_bound_frac", 1e-6);
  opt.SetNumericValue("warm_start_slack_bound_push", 1e-6);
  opt.SetNumericValue("warm_start_slack_bound_frac", 1e-6);
  // Bound multipliers shifted from the previous solution that are near zero would cap the first
  // steps at the fraction-to-boundary; pushing them to 1e-3 halved the warm iterations.
  opt.SetNumericValue("warm_start_mult_bound_push", 1e-3);
  // One factorization per iteration unless the step is rejected (the MPC's KKT systems are
  // well conditioned near a warm start).
  opt.SetStringValue("fast_step_computation", "yes");
  if (app_->Initialize() != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("mpc: Ipopt failed to initialize");
  }
}

SolveOutcome MpcSolver::Solve(const MpcParameters& parameters, int steps_since_solution) {
  SolveOutcome out = SolveIpopt(parameters, steps_since_solution);
  if (kind_ == MpcSolverKind::kIpopt && out.warm && !out.ok && !out.inexact) {
    // A warm start at mu 1e-8 can stall when the problem moved (a new obstacle slot, a
    // rebuilt GP posterior): retry once from a cold start before reporting a failure.
    SolveOutcome cold = SolveIpopt(parameters, 0);
    cold.iterations += out.iterations;
    cold.wall_ms += out.wall_ms;
    cold.linear_solver_ms += out.linear_solver_ms;
    cold.callbacks += out.callbacks;
    cold.status = out.status + "; cold retry: " + cold.status;
    return cold;
  }
  return out;
}

SolveOutcome MpcSolver::SolveIpopt(const MpcParameters& parameters, int steps_since_solution) {
  SolveOutcome out;
  nlp_->SetParameters(parameters);
  out.warm = nlp_->PrepareStart(steps_since_solution, kind_ == MpcSolverKind::kIpopt);
  if (kind_ == MpcSolverKind::kSqpRti) return SolveSqp(out.warm);
  Ipopt::OptionsList& opt = *app_->Options();
  opt.SetStringValue("warm_start_init_point", out.warm ? "yes" : "no");
  // A warm start sits next to the solution: start the barrier there (mu_init 1e-8) and accept
  // the first iterate within acceptable_tol; a cold start keeps Ipopt's usual path.
  opt.SetNumericValue("mu_init", out.warm ? 1e-8 : 1e-1);
  opt.SetIntegerValue("acceptable_iter", out.warm ? 1 : 3);
  const CallbackTimes callbacks_before = nlp_->callback_times();
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app_->OptimizeTNLP(nlp_);
  out.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  out.callbacks = nlp_->callback_times() - callbacks_before;
  out.linear_solver_ms = LinearSolverMs(*app_);
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app_->Statistics();
  if (IsValid(stats)) out.iterations = stats->IterationCount();
  out.status = StatusName(status);
  out.ok = (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) &&
           nlp_->LastSolveSucceeded();
  out.inexact = !out.ok && nlp_->LastSolveInexact();
  return out;
}

SolveOutcome MpcSolver::SolveSqp(bool warm) {
  SolveOutcome out;
  out.warm = warm;
  // No TNLP callback runs here (the QP is built by SqpStep): out.callbacks stays zero.
  const auto start = std::chrono::steady_clock::now();
  const int steps = warm ? 1 : kColdSqpSteps;
  for (int i = 0; i < steps; ++i) {
    const SqpStepOutcome step = nlp_->SqpStep(qp_solver_);
    out.iterations += step.qp_iterations;
    out.status = step.status;
    if (step.ok || step.inexact) {
      // The stored solution is this step's: a converged earlier cold step does not make an
      // inexact later one exact.
      out.ok = step.ok;
      out.inexact = step.inexact;
    }  // a failed later cold step keeps the earlier stored solution and its flags
    if (!(step.ok || step.inexact) || step.step_norm < kColdSqpStepTolerance) break;
  }
  out.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace auvsim
