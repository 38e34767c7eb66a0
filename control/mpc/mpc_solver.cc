#include "control/mpc/mpc_solver.h"

#include <IpSolveStatistics.hpp>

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

}  // namespace

MpcSolver::MpcSolver(Ipopt::SmartPtr<MpcNlpBase> nlp, const IpoptSpec& o)
    : nlp_(nlp), app_(IpoptApplicationFactory()) {
  Ipopt::OptionsList& opt = *app_->Options();
  opt.SetStringValue("sb", "yes");
  opt.SetIntegerValue("print_level", o.print_level);
  opt.SetStringValue("hessian_approximation", "exact");
  opt.SetNumericValue("tol", o.tol);
  opt.SetNumericValue("acceptable_tol", o.acceptable_tol);
  opt.SetIntegerValue("acceptable_iter", 3);
  opt.SetIntegerValue("max_iter", o.max_iter);
  opt.SetNumericValue("max_cpu_time", o.max_cpu_time);
  opt.SetNumericValue("neg_curv_test_tol", 1e-11);
  opt.SetIntegerValue("mumps_mem_percent", 5);
  opt.SetNumericValue("warm_start_bound_push", 1e-6);
  opt.SetNumericValue("warm_start_bound_frac", 1e-6);
  opt.SetNumericValue("warm_start_slack_bound_push", 1e-6);
  opt.SetNumericValue("warm_start_slack_bound_frac", 1e-6);
  opt.SetNumericValue("warm_start_mult_bound_push", 1e-6);
  if (app_->Initialize() != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("mpc: Ipopt failed to initialize");
  }
}

SolveOutcome MpcSolver::Solve(const MpcParameters& parameters, int steps_since_solution) {
  SolveOutcome out;
  nlp_->SetParameters(parameters);
  out.warm = nlp_->PrepareStart(steps_since_solution);
  Ipopt::OptionsList& opt = *app_->Options();
  opt.SetStringValue("warm_start_init_point", out.warm ? "yes" : "no");
  opt.SetNumericValue("mu_init", out.warm ? 1e-3 : 1e-1);
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app_->OptimizeTNLP(nlp_);
  out.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app_->Statistics();
  if (IsValid(stats)) out.iterations = stats->IterationCount();
  out.status = StatusName(status);
  out.ok = (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) &&
           nlp_->LastSolveSucceeded();
  out.inexact = !out.ok && nlp_->LastSolveInexact();
  return out;
}

}  // namespace auvsim
