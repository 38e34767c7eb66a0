// GP library figures: one prediction (+ Jacobian) with 100 FITC inducing points, training
// (k-means inducing points + hyperparameter fit) on 2000 points, and an MPC vs GP-MPC solve.
// Synthetic residual-like data: 5 inputs (three velocities, two actuator inputs), smooth
// targets with 1 % noise.

#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "control/gp/gp_model.h"
#include "control/gp/seeded_uniform.h"
#include "control/gp_mpc/gp_mpc_controller.h"
#include "control/gp_mpc/gp_residual_model.h"
#include "control/mpc/mpc_controller.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

constexpr int kInputs = 5;

void MakeData(int n, int outputs, Eigen::MatrixXd* x, Eigen::MatrixXd* y) {
  std::mt19937 generator(42);
  x->resize(n, kInputs);
  y->resize(n, outputs);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < kInputs; ++j) (*x)(i, j) = 2.0 * SeededUniform(&generator) - 1.0;
    for (int o = 0; o < outputs; ++o) {
      (*y)(i, o) = std::sin(1.5 * (*x)(i, o % kInputs)) * (*x)(i, 3) +
                   0.3 * (*x)(i, 4) * (*x)(i, (o + 1) % kInputs) +
                   0.01 * (SeededUniform(&generator) - 0.5);
    }
  }
}

GpModel TrainModel(int n, int outputs, int inducing) {
  Eigen::MatrixXd x, y;
  MakeData(n, outputs, &x, &y);
  GpTrainingOptions options;
  options.inducing_points = inducing;
  std::vector<std::string> output_names;
  for (int o = 0; o < outputs; ++o) {
    std::string name = "y";
    name += std::to_string(o);  // not "y" + ...: GCC 12 -Wrestrict false positive
    output_names.push_back(name);
  }
  return TrainGpModel(x, y, {"u", "v", "r", "delta_r", "n"}, output_names, options);
}

// Trained once per output count: Google Benchmark calls a benchmark function several times
// (iteration-count estimation, repetitions), and training is not what is measured here.
const GpModel& CachedModel(int outputs) {
  static std::map<int, GpModel> models;
  auto it = models.find(outputs);
  if (it == models.end()) it = models.emplace(outputs, TrainModel(600, outputs, 100)).first;
  return it->second;
}

void BM_GpPredictMeanAndJacobian(benchmark::State& state) {
  const int outputs = static_cast<int>(state.range(0));
  const GpModel& model = CachedModel(outputs);
  const Eigen::VectorXd query = Eigen::VectorXd::Constant(kInputs, 0.2);
  Eigen::VectorXd mean(outputs);
  Eigen::MatrixXd jacobian(outputs, kInputs);
  for (auto _ : state) {
    model.PredictMean(query, &mean, &jacobian);
    benchmark::DoNotOptimize(mean.data());
    benchmark::DoNotOptimize(jacobian.data());
  }
  state.counters["inducing"] = model.posterior(0).basis_size();
}
BENCHMARK(BM_GpPredictMeanAndJacobian)
    ->Arg(1)
    ->Arg(3)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_GpPredictVariance(benchmark::State& state) {
  const GpModel& model = CachedModel(1);
  const Eigen::VectorXd query = Eigen::VectorXd::Constant(kInputs, 0.2);
  for (auto _ : state) benchmark::DoNotOptimize(model.PredictVariance(query, false));
}
BENCHMARK(BM_GpPredictVariance)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// Training as the controller does it: standardise, fit hyperparameters on a 400-point subset
// (exact likelihood, 3 starts), k-means for 100 inducing points, FITC posterior on all 2000.
void BM_GpTrain2000Points(benchmark::State& state) {
  Eigen::MatrixXd x, y;
  MakeData(2000, 1, &x, &y);
  GpTrainingOptions options;
  options.inducing_points = 100;
  options.max_fit_points = static_cast<int>(state.range(0));
  for (auto _ : state) {
    benchmark::DoNotOptimize(TrainGpModel(x, y, {"u", "v", "r", "delta_r", "n"}, {"y0"}, options));
  }
}
BENCHMARK(BM_GpTrain2000Points)
    ->Arg(400)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

// MPC vs GP-MPC on the same plant: 15 s of closed loop (plant at its physics rate, controller
// every period, no measurement noise) from the start of a world pair; the counter
// solve_ms_median is the median wall time of the loop's 150 solves. Arg 0 picks the pair, Arg 1
// the controller (0 nominal MPC, 1 GP-MPC with the world's in-run GP, trained once outside the
// timing).
struct WorldPair {
  const char* mpc;
  const char* gp_mpc;
};
constexpr WorldPair kPairs[] = {
    {"worlds/gp/static_c_current_mpc.yaml", "worlds/gp/static_c_current_gp_mpc.yaml"},
    {"worlds/gp/track_spiral_fouled_mpc.yaml", "worlds/gp/track_spiral_fouled_gp_mpc.yaml"},
};

World LoadBenchWorld(const char* relative) {
  return CompileWorld(LoadWorldFile(std::filesystem::path(AUVSIM_SOURCE_DIR) / relative));
}

std::shared_ptr<const ResidualGpSlot> CachedResidual(int pair) {
  static std::map<int, std::shared_ptr<const ResidualGpSlot>> cache;
  auto& slot = cache[pair];
  if (!slot) {
    const World world = LoadBenchWorld(kPairs[pair].gp_mpc);
    slot = std::make_shared<const ResidualGpSlot>(ResidualGpSlot{ObtainResidualGp(world).model});
  }
  return slot;
}

void BM_ClosedLoopSolve(benchmark::State& state) {
  const int pair = static_cast<int>(state.range(0));
  const bool with_gp = state.range(1) == 1;
  const World world = LoadBenchWorld(with_gp ? kPairs[pair].gp_mpc : kPairs[pair].mpc);
  const std::shared_ptr<const ResidualGpSlot> residual = with_gp ? CachedResidual(pair) : nullptr;
  std::map<std::string, std::map<std::string, double>> metrics;
  for (auto _ : state) {
    Simulation simulation(
        world, with_gp ? MakeResidualMpcController(world, residual) : MakeMpcController(world));
    for (int k = 0; k < 150 && !simulation.done(); ++k) simulation.Step();
    metrics = simulation.Finish().controller_metrics;
  }
  state.counters["solve_ms_median"] = metrics["mpc"]["solve_ms.median"];
  state.counters["failures"] = metrics["mpc"]["failures"];
}
BENCHMARK(BM_ClosedLoopSolve)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

// What one GP-MPC stage asks of the GP on Jet2: means, Jacobian and one Hessian per output, on
// the tracking layout (12 inputs, 6 outputs, 100 inducing points) of the fouled-spiral pair.
void BM_GpPredictMeanDerivativesTracking(benchmark::State& state) {
  const GpModel& gp = *CachedResidual(1)->model;
  const Eigen::VectorXd query = gp.data().training_inputs.row(0).transpose();
  Eigen::VectorXd mean;
  Eigen::MatrixXd jacobian;
  std::vector<Eigen::MatrixXd> hessians;
  for (auto _ : state) {
    gp.PredictMeanDerivatives(query, &mean, &jacobian, &hessians);
    benchmark::DoNotOptimize(hessians.data());
  }
  state.counters["inputs"] = gp.input_dimension();
  state.counters["inducing"] = gp.posterior(0).basis_size();
}
BENCHMARK(BM_GpPredictMeanDerivativesTracking)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace auvsim

BENCHMARK_MAIN();
