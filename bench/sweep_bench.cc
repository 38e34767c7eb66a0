// Sweep figures (docs/sweeps.md):
//   BM_ExpandValidateSubmit10k  a 10 000-run sweep of the paper's static_c (random currents and
//                               obstacle positions): read, expand, validate every run against
//                               the world, write the folder and build the sbatch submission
//                               (a dry run: the argv and scripts, sbatch is not called). <= 5 s
//   BM_Report10k                `sweep report` over 10 000 done runs (copies of one real run
//                               folder, hard-linked): results.csv, summary.json, plots (the
//                               overlay reads 200 trajectories) and report.html. <= 10 s
// The local executor's speed-up and Slurm's per-run overhead need child processes and a
// cluster: bench/sweep_executors.sh measures them.

#include <benchmark/benchmark.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sweep/expansion.h"
#include "sweep/report.h"
#include "sweep/slurm_executor.h"
#include "sweep/sweep_dir.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = AUVSIM_SOURCE_DIR;

constexpr const char* kSweep10k = R"(world: static_c.yaml
seed: 5
set:
  environment.current.velocity: [0, 0, 0]
random:
  samples: 10000
  draw:
    environment.current.velocity[0]: {uniform: [-0.2, 0.2]}
    environment.current.velocity[1]: {uniform: [-0.2, 0.2]}
    obstacles[0].cylinder.position[0]: {uniform: [38, 40]}
    obstacles[1].cylinder.position[1]: {normal: {mean: 12, std: 0.5}}
)";

fs::path TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("auvsim_sweep_bench_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void BM_ExpandValidateSubmit10k(benchmark::State& state) {
  const fs::path dir = TempDir("expand");
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(dir / "out");
    state.ResumeTiming();
    const SweepSpec spec = ReadSweepString(kSweep10k, "bench.yaml", kSource / "worlds/paper");
    const Manifest manifest = ExpandSweep(spec);
    ValidateAgainstWorld(spec, manifest);
    const SweepDir sweep = CreateSweepDir(dir / "out", spec, manifest);
    SlurmSubmitOptions options;
    options.program = "/usr/local/bin/auvsim";
    options.dry_run = true;
    const SlurmSubmission submission = SubmitToSlurm(sweep, options);
    benchmark::DoNotOptimize(submission.array_argv.size());
    state.counters["runs"] = static_cast<double>(manifest.runs.size());
    state.counters["tasks"] = static_cast<double>(submission.tasks.size());
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_ExpandValidateSubmit10k)->Unit(benchmark::kMillisecond)->Iterations(3);

// A sweep folder of 10 000 done runs, each a hard-linked copy of one real run of static_c.
fs::path MakeDoneSweep(const fs::path& dir) {
  const std::string binary = (fs::path(AUVSIM_BINARY_DIR) / "auvsim").string();
  const fs::path one = dir / "one";
  const std::string world = (kSource / "worlds/paper/static_c.yaml").string();
  const pid_t pid = fork();
  if (pid == 0) {
    execl(binary.c_str(), binary.c_str(), "run", world.c_str(), "--out", one.c_str(), "--no-render",
          "--quiet", "--set", "mission.duration=20", nullptr);
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!fs::exists(one / "metrics.json")) throw std::runtime_error("cannot run " + binary);
  const SweepSpec spec = ReadSweepString(kSweep10k, "bench.yaml", kSource / "worlds/paper");
  const SweepDir sweep = CreateSweepDir(dir / "out", spec, ExpandSweep(spec));
  for (const Manifest::Run& run : sweep.manifest.runs) {
    fs::create_directories(sweep.RunDir(run.id));
    for (const auto& file : fs::directory_iterator(one)) {
      if (file.is_regular_file()) {
        fs::create_hard_link(file.path(), sweep.RunDir(run.id) / file.path().filename());
      }
    }
  }
  return dir / "out";
}

void BM_Report10k(benchmark::State& state) {
  const fs::path dir = TempDir("report");
  const fs::path out = MakeDoneSweep(dir);
  const SweepDir sweep = OpenSweepDir(out);
  for (auto _ : state) {
    const ReportFiles files = WriteSweepReport(sweep, {});
    state.counters["rows"] = static_cast<double>(files.rows);
    state.counters["plots"] = static_cast<double>(files.plots.size());
  }
  fs::remove_all(dir);
}
BENCHMARK(BM_Report10k)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace auvsim

BENCHMARK_MAIN();
