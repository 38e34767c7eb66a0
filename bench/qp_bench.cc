// The structured QP solver (control/qp/riccati_ipm.h) on the QPs the SQP-RTI controller solves:
// the closed loops of mpc_bench's three paper worlds (controller.mpc.solver sqp_rti) are run once
// with a solver that records every QP, and the recorded QPs are then solved again and again.
// Reports per solve: mean and median wall time (us), interior-point iterations, time per
// iteration, heap allocations, and the QP's shape (state size, inputs and rows of stage 0,
// inputs left in the Riccati recursion after the slack elimination). BM_Qp/*/unreduced runs
// the recursion over every input (RiccatiIpmOptions::eliminate_slacks false). /warm solves each
// QP from the start the controller gave it (the previous period's solution, shifted; the cold
// start where it gave none), /cold from the cold start; `warm` counts the QPs that had a start,
// `cold_retries` those whose warm solve failed and was repeated cold.
//   build-*/qp_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "control/models/prediction_model_registry.h"
#include "control/mpc/mpc_config.h"
#include "control/mpc/mpc_controller.h"
#include "control/mpc/mpc_nlp_impl.h"
#include "control/qp/riccati_ipm.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"

// Every heap allocation of the process, counted (the solves' share is read around them):
// malloc itself, as Eigen allocates with it and operator new goes through it (glibc).
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, size);
}
}

namespace auvsim {
namespace {

// A closed loop's QPs and the options its controller solved them with.
struct RecordedQps {
  RiccatiIpmOptions options;
  std::vector<OcpQp> qps;
  std::vector<std::optional<QpStart>> starts;  // per QP
};

// Solves as the controller's solver does, keeping a copy of each QP.
class RecordingIpm final : public RiccatiIpm {
 public:
  RecordingIpm(RiccatiIpmOptions options, RecordedQps* sink) : RiccatiIpm(options), sink_(sink) {}
  QpResult Solve(const OcpQp& qp, const QpStart* start) const override {
    sink_->qps.push_back(qp);
    sink_->starts.push_back(start ? std::optional<QpStart>(*start) : std::nullopt);
    return RiccatiIpm::Solve(qp, start);
  }

 private:
  RecordedQps* sink_;
};

// The nominal MPC NLP, its SQP steps solved by a RecordingIpm with the controller's options.
class RecordingNlp final : public MpcNlpBase {
 public:
  using Index = Ipopt::Index;
  using Number = Ipopt::Number;
  RecordingNlp(MpcNlpBase* inner, RecordedQps* sink) : inner_(inner), sink_(sink) {}
  int StateSize() const override { return inner_->StateSize(); }
  int InputSize() const override { return inner_->InputSize(); }
  void SetParameters(const MpcParameters& p) override { inner_->SetParameters(p); }
  bool PrepareStart(int steps, bool resimulate) override {
    return inner_->PrepareStart(steps, resimulate);
  }
  bool HasSolution() const override { return inner_->HasSolution(); }
  bool LastSolveSucceeded() const override { return inner_->LastSolveSucceeded(); }
  bool LastSolveInexact() const override { return inner_->LastSolveInexact(); }
  Ipopt::SolverReturn LastStatus() const override { return inner_->LastStatus(); }
  Eigen::VectorXd SolutionInput(int k) const override { return inner_->SolutionInput(k); }
  Eigen::VectorXd SolutionState(int k) const override { return inner_->SolutionState(k); }
  double MaxSlack() const override { return inner_->MaxSlack(); }
  StateSlack MaxStateSlack() const override { return inner_->MaxStateSlack(); }
  Eigen::MatrixXd StateJacobian(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const override {
    return inner_->StateJacobian(x, u);
  }
  void ForgetSolution() override { inner_->ForgetSolution(); }
  SqpStepOutcome SqpStep(const RiccatiIpm& qp_solver) override {
    sink_->options = qp_solver.options();
    const RecordingIpm recording(qp_solver.options(), sink_);
    return inner_->SqpStep(recording);
  }
  // The SQP path never runs Ipopt on the NLP; these forward for completeness of the TNLP.
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    return inner_->get_nlp_info(n, m, nnz_jac, nnz_h, style);
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    return inner_->get_bounds_info(n, xl, xu, m, gl, gu);
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* zl, Number* zu,
                          Index m, bool init_lambda, Number* lambda) override {
    return inner_->get_starting_point(n, init_x, x, init_z, zl, zu, m, init_lambda, lambda);
  }
  bool eval_f(Index n, const Number* x, bool new_x, Number& f) override {
    return inner_->eval_f(n, x, new_x, f);
  }
  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* g) override {
    return inner_->eval_grad_f(n, x, new_x, g);
  }
  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    return inner_->eval_g(n, x, new_x, m, g);
  }
  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele, Index* rows,
                  Index* cols, Number* values) override {
    return inner_->eval_jac_g(n, x, new_x, m, nele, rows, cols, values);
  }
  bool eval_h(Index n, const Number* x, bool new_x, Number obj, Index m, const Number* lambda,
              bool new_lambda, Index nele, Index* rows, Index* cols, Number* values) override {
    return inner_->eval_h(n, x, new_x, obj, m, lambda, new_lambda, nele, rows, cols, values);
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* zl,
                         const Number* zu, Index m, const Number* g, const Number* lambda,
                         Number obj, const Ipopt::IpoptData* data,
                         Ipopt::IpoptCalculatedQuantities* cq) override {
    inner_->finalize_solution(status, n, x, zl, zu, m, g, lambda, obj, data, cq);
  }

 private:
  Ipopt::SmartPtr<MpcNlpBase> inner_;
  RecordedQps* sink_;
};

// The QPs of `seconds` of the world's sqp_rti closed loop.
RecordedQps RecordQps(const std::string& world_file, double seconds) {
  const LoadedWorld loaded = LoadWorldFile(std::string(AUVSIM_SOURCE_DIR) + "/" + world_file,
                                           {"controller.mpc.solver=sqp_rti"});
  const World world = CompileWorld(loaded);
  RecordedQps recorded;
  MpcExtension extension;
  extension.make_nlp = [&](const MpcConfig& config) -> MpcNlpBase* {
    MpcNlpBase* nominal = WithNominalModel(world.spec, [&](const auto& model) -> MpcNlpBase* {
      return new MpcNlp<std::decay_t<decltype(model)>>(model, config);
    });
    return new RecordingNlp(nominal, &recorded);
  };
  Simulation simulation(world, MakeMpcController(world, extension));
  simulation.AdvanceTo(seconds);
  return recorded;
}

struct Case {
  const char* name;
  const char* world;
  double seconds;
};
constexpr Case kCases[] = {
    {"horizontal_p15_static_c", "worlds/paper/static_c.yaml", 60.0},
    {"model3d_p10_3d_a", "worlds/paper/3d_a.yaml", 60.0},
    {"tracking6dof_p20_spiral_feasible", "worlds/paper/track_spiral_feasible.yaml", 40.0},
};

// Inputs of stage 0 that are not slacks: nonzero columns of B (what the recursion keeps).
int DynamicInputs(const OcpQpStage& s) {
  int n = 0;
  for (int j = 0; j < s.nu(); ++j) n += !s.B.col(j).isZero(0.0);
  return n;
}

void SolveRecorded(benchmark::State& state, const RecordedQps* recorded, bool eliminate,
                   bool warm) {
  const std::vector<OcpQp>* qps = &recorded->qps;
  RiccatiIpmOptions options = recorded->options;  // the controller's
  options.eliminate_slacks = eliminate;
  const RiccatiIpm solver(options);
  std::vector<double> solve_us;
  long iterations = 0, solves = 0, allocations = 0, failures = 0, started = 0, retries = 0;
  for (auto _ : state) {
    for (size_t i = 0; i < qps->size(); ++i) {
      const OcpQp& qp = (*qps)[i];
      const std::optional<QpStart>& qp_start = recorded->starts[i];
      const QpStart* given = warm && qp_start ? &*qp_start : nullptr;
      const long allocations_before = g_allocations.load(std::memory_order_relaxed);
      const auto start = std::chrono::steady_clock::now();
      const QpResult r = solver.Solve(qp, given);
      const auto end = std::chrono::steady_clock::now();
      allocations += g_allocations.load(std::memory_order_relaxed) - allocations_before;
      solve_us.push_back(std::chrono::duration<double, std::micro>(end - start).count());
      iterations += r.iterations;
      failures += !r.ok();
      started += given != nullptr;
      retries += given && !r.warm_started;
      ++solves;
      benchmark::DoNotOptimize(r.solution.x.back().data());
    }
  }
  double total_us = 0.0;
  for (double t : solve_us) total_us += t;
  std::nth_element(solve_us.begin(), solve_us.begin() + solve_us.size() / 2, solve_us.end());
  const OcpQpStage& first = qps->front().stages.front();
  state.counters["qps"] = static_cast<double>(qps->size());
  state.counters["nx"] = first.nx();
  state.counters["nu"] = first.nu();
  state.counters["nu_dynamic"] = DynamicInputs(first);
  state.counters["rows"] = first.rows();
  state.counters["solve_us_mean"] = total_us / solves;
  state.counters["solve_us_median"] = solve_us[solve_us.size() / 2];
  state.counters["iterations"] = static_cast<double>(iterations) / solves;
  state.counters["us_per_iteration"] = total_us / iterations;
  state.counters["allocations"] = static_cast<double>(allocations) / solves;
  state.counters["failures"] = static_cast<double>(failures) / (solves / qps->size());
  state.counters["warm"] = static_cast<double>(started) / (solves / qps->size());
  state.counters["cold_retries"] = static_cast<double>(retries) / (solves / qps->size());
}

void RegisterQpBenchmarks() {
  static std::vector<RecordedQps> recorded;  // outlives the benchmarks
  recorded.reserve(std::size(kCases));
  for (const Case& c : kCases) {
    recorded.push_back(RecordQps(c.world, c.seconds));
    for (const bool warm : {false, true}) {
      for (const bool eliminate : {true, false}) {
        const std::string name = std::string("BM_Qp/") + c.name + (warm ? "/warm" : "/cold") +
                                 (eliminate ? "/eliminated" : "/unreduced");
        benchmark::RegisterBenchmark(name.c_str(), SolveRecorded, &recorded.back(), eliminate, warm)
            ->Unit(benchmark::kMillisecond)
            ->MinTime(2.0);
      }
    }
  }
}

}  // namespace
}  // namespace auvsim

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  auvsim::RegisterQpBenchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
