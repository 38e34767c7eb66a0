#include "control/mpc/mpc_solver.h"

#include <IpIpoptData.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTimingStatistics.hpp>
#include <IpUtils.hpp>

#include <chrono>
#include <stdexcept>

#include "control/mpc/ipopt_linear_solver.h"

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

// The SQP step's QPs are convex by construction: their stage costs are the world's
// nonnegative weights (checked when the world is loaded), the slack penalties and the convex
// part of the dynamics' curvature (MpcNlp::ConvexPart). The cost-only convexity check is skipped.
RiccatiIpmOptions SqpQpOptions() {
  RiccatiIpmOptions options;
  options.max_iterations = 50;
  options.tolerance = 1e-8;
  options.check_convexity = false;
  return options;
}

}  // namespace

MpcSolver::MpcSolver(Ipopt::SmartPtr<MpcNlpBase> nlp, const IpoptSpec& o, MpcSolverKind kind)
    : kind_(kind),
      qp_solver_(SqpQpOptions()),
      nlp_(nlp),
      app_(IpoptApplicationFactory()),
      max_cpu_time_s_(o.max_cpu_time) {
  Ipopt::OptionsList& opt = *app_->Options();
  opt.SetStringValue("sb", "yes");
  opt.SetIntegerValue("print_level", o.print_level);
  opt.SetStringValue("hessian_approximation", "exact");
  opt.SetNumericValue("tol", o.tol);
  opt.SetNumericValue("acceptable_tol", o.acceptable_tol);
  opt.SetIntegerValue("max_iter", o.max_iter);
  opt.SetNumericValue("neg_curv_test_tol", 1e-11);
  opt.SetIntegerValue("mumps_mem_percent", 5);
  // The MPC's KKT systems are small (a few hundred rows) and already scaled by Ipopt's NLP
  // scaling: MUMPS' own row/column scaling and its weighted-matching permutation cost a pass per
  // factorization and bought no iteration; AMD orders the banded stage structure as well as the
  // automatic choice. Together 12 % of a horizontal solve, 32 % of a 6-DOF one (mpc_bench).
  opt.SetIntegerValue("mumps_scaling", 0);
  opt.SetIntegerValue("mumps_permuting_scaling", 0);
  opt.SetIntegerValue("mumps_pivot_order", 0);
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
  if (o.linear_solver == "ldlt") UseLdltLinearSolver(opt);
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
  // A warm start sits next to the solution: start the barrier there and accept the first
  // iterate within acceptable_tol; a cold start keeps Ipopt's usual path. mu_init 1e-6 matches
  // the warm start's bound push (1e-6): at 1e-8 the pushed slacks sit far off the central path
  // and the first steps are cut by the fraction-to-the-boundary rule (one more iteration in
  // the median 3-D solve; mpc_bench, 1e-8 / 1e-7 / 1e-6 / 1e-5 / 1e-4 compared).
  opt.SetNumericValue("mu_init", out.warm ? 1e-6 : 1e-1);
  opt.SetIntegerValue("acceptable_iter", out.warm ? 1 : 3);
  const CallbackTimes callbacks_before = nlp_->callback_times();
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = Optimize();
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

Ipopt::ApplicationReturnStatus MpcSolver::Optimize() {
  // The NLP's sparsity never changes (fixed horizon and obstacle slots): after the first solve,
  // ReOptimizeTNLP with warm_start_same_structure keeps Ipopt's objects, the KKT matrix's
  // structure and MUMPS' symbolic factorization instead of rebuilding them on every call.
  Ipopt::OptionsList& opt = *app_->Options();
  if (structure_built_) {
    opt.SetStringValue("warm_start_same_structure", "yes");
    // Ipopt 3.11 measures max_cpu_time from its IpoptData's construction, which a reused
    // structure keeps: give this solve its budget on top of the CPU time already spent.
    const double spent_s = Ipopt::CpuTime() - app_->IpoptDataObject()->cpu_time_start();
    opt.SetNumericValue("max_cpu_time", spent_s + max_cpu_time_s_);
    const Ipopt::ApplicationReturnStatus status = app_->ReOptimizeTNLP(nlp_);
    if (status != Ipopt::Unrecoverable_Exception && status != Ipopt::Internal_Error) {
      return status;
    }
    // Ipopt refused the reuse (its INVALID_WARMSTART checks): rebuild from scratch.
    structure_built_ = false;
  }
  opt.SetStringValue("warm_start_same_structure", "no");
  opt.SetNumericValue("max_cpu_time", max_cpu_time_s_);
  const Ipopt::ApplicationReturnStatus status = app_->OptimizeTNLP(nlp_);
  structure_built_ = status != Ipopt::Unrecoverable_Exception && status != Ipopt::Internal_Error &&
                     status != Ipopt::Invalid_Option && status != Ipopt::Invalid_Problem_Definition;
  return status;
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
    out.linearize_ms += step.linearize_ms;
    out.qp_ms += step.qp_ms;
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
