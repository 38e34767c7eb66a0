// Render throughput at 640x480 on a showcase-like scene (vehicle, six obstacles, seabed, trail,
// plan, constraint shells, overlay): frames per second per camera and backend, the cost of each
// output stage (PNG, video encoding), and a whole 60 s run at 30 fps (1801 frames) through
// RenderRunDirectory with video and plots, and with or without PNG frames: the issue's
// throughput figure. Figures only; nothing is asserted. The synthetic run lives in a fresh
// temporary folder, removed at exit.
//
//   build/bench/render_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only

#include <benchmark/benchmark.h>

#include <stdlib.h>  // mkdtemp

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/record/csv_writer.h"
#include "engine/record/run_schema.h"
#include "render/camera.h"
#include "render/gl_context.h"
#include "render/gl_drawer.h"
#include "render/image.h"
#include "render/render_run.h"
#include "render/scene.h"
#include "render/video_encoder.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 640, kHeight = 480;
constexpr double kDuration = 60.0, kFps = 30.0;

World ShowcaseWorld() {
  World world;
  WorldSpec& spec = world.spec;
  spec.name = "render_bench";
  spec.environment.seabed_depth = 15.0;
  for (int i = 0; i < 4; ++i) {
    EllipsoidSpec rock;
    rock.position = Vec3(15.0 + 18.0 * i, (i % 2 ? 3.0 : -3.0), 6.0);
    rock.radii = Vec3(3.0, 2.0, 2.0);
    spec.obstacles.push_back(rock);
  }
  for (int i = 0; i < 2; ++i) {
    CylinderSpec pillar;
    pillar.position = Vec3(30.0 + 30.0 * i, (i ? -6.0 : 6.0), 9.0);
    pillar.radii = Eigen::Vector2d(1.5, 1.5);
    pillar.height = 12.0;
    spec.obstacles.push_back(pillar);
  }
  spec.mission.goal = GoalSpec{Vec3(90, 0, 5), 2.0};
  spec.render.width = kWidth;
  spec.render.height = kHeight;
  spec.render.fps = kFps;
  world.meshes.resize(spec.obstacles.size());
  return world;
}

fs::path MakeUniqueTempDir() {
  std::string pattern = (fs::temp_directory_path() / "auvsim_render_bench_XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp " + pattern + " failed");
  return pattern;
}

// A 60 s weaving run at 1.5 m/s recorded at 20 Hz with a plan, shells and a solve every row
// (so the plots are those of an MPC run).
void WriteShowcaseRun(const fs::path& dir) {
  std::ofstream trajectory(dir / "trajectory.csv"), plan(dir / "plan.csv"),
      constraints(dir / "constraints.csv"), solves(dir / "solves.csv");
  trajectory << "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,thrust,rudder,stern,clearance_m\n";
  plan << "t,stage,x,y,z\n";
  constraints << CsvHeader(run_schema::kConstraintColumns);
  solves << CsvHeader(run_schema::kSolveColumns);
  for (int i = 0; i <= static_cast<int>(kDuration * 20); ++i) {
    const double t = i / 20.0, x = 1.5 * t, y = 4.0 * std::sin(0.2 * t);
    const double psi = std::atan2(0.8 * std::cos(0.2 * t), 1.5);
    trajectory << t << "," << x << "," << y << ",5,0,0," << psi << ",1.5,0,0,0,0,0,3.86,"
               << 0.1 * std::sin(0.2 * t) << ",0,3\n";
    for (int stage = 0; stage <= 15; ++stage) {
      const double ts = t + 0.1 * stage;
      plan << t << "," << stage << "," << 1.5 * ts << "," << 4.0 * std::sin(0.2 * ts) << ",5\n";
    }
    const int nearest = std::min(3, static_cast<int>(x / 18.0));
    constraints << t << "," << nearest << ",ellipsoid," << 15.0 + 18.0 * nearest << ","
                << (nearest % 2 ? 3.0 : -3.0) << ",6,3.8,2.8,2.8,1,0,0,0\n";
    solves << t << "," << 2.0 + 0.5 * std::sin(t) << ",3,0,0\n";
  }
}

struct Fixture {
  World world = ShowcaseWorld();
  fs::path dir = MakeUniqueTempDir();
  RunRecord record = (WriteShowcaseRun(dir), ReadRunRecord(dir));
  SceneBuilder builder{world, record};
  ~Fixture() {
    std::error_code ignored;  // a failed clean-up must not turn the figures into a crash
    fs::remove_all(dir, ignored);
  }
};

Fixture& Shared() {
  static Fixture fixture;
  return fixture;
}

// Benchmark argument "backend": 0 = OSMesa, 1 = EGL surfaceless (both llvmpipe).
const char* Backend(const benchmark::State& state, int index) {
  return state.range(index) == 1 ? "egl" : "osmesa";
}

void BM_DrawAndReadback(benchmark::State& state) {
  Fixture& f = Shared();
  const auto context = CreateGlContext(Backend(state, 1));
  GlDrawer drawer(*context, kWidth, kHeight, static_cast<int>(state.range(0)));
  Image image;
  double draw = 0, readback = 0;
  int frame = 0;
  for (auto _ : state) {
    const double t = std::fmod(frame++ / kFps, kDuration);
    const Scene scene = f.builder.Build(t);
    const CameraView view = MakeCameraView({"chase"}, scene, 4.0 / 3.0);
    const auto start = std::chrono::steady_clock::now();
    drawer.Draw(scene, view);
    const auto drawn = std::chrono::steady_clock::now();
    drawer.ReadPixels(&image);
    draw += std::chrono::duration<double>(drawn - start).count();
    readback += std::chrono::duration<double>(std::chrono::steady_clock::now() - drawn).count();
  }
  state.SetItemsProcessed(state.iterations());  // items/s = frames per second
  state.counters["draw_ms"] = 1e3 * draw / state.iterations();
  state.counters["readback_ms"] = 1e3 * readback / state.iterations();
  state.SetLabel(context->renderer());
}
BENCHMARK(BM_DrawAndReadback)
    ->ArgsProduct({{0, 4}, {0, 1}})
    ->ArgNames({"msaa", "backend"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Frames per second of each camera (draw + readback, no MSAA) on the default backend.
const char* const kCameras[] = {"chase", "top", "orbit", "fixed"};

void BM_CameraDraw(benchmark::State& state) {
  Fixture& f = Shared();
  const auto context = CreateGlContext("auto");
  GlDrawer drawer(*context, kWidth, kHeight, 0);
  const CameraSettings camera{kCameras[state.range(0)], Vec3(-10, 8, -2), Vec3(40, 0, 6)};
  Image image;
  int frame = 0;
  for (auto _ : state) {
    const Scene scene = f.builder.Build(std::fmod(frame++ / kFps, kDuration));
    drawer.Draw(scene, MakeCameraView(camera, scene, 4.0 / 3.0));
    drawer.ReadPixels(&image);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(kCameras[state.range(0)]) + " on " + context->backend());
}
BENCHMARK(BM_CameraDraw)
    ->DenseRange(0, 3)
    ->ArgName("camera")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_PngWrite(benchmark::State& state) {
  Fixture& f = Shared();
  const auto context = CreateGlContext("osmesa");
  GlDrawer drawer(*context, kWidth, kHeight, 0);
  const Scene scene = f.builder.Build(20.0);
  drawer.Draw(scene, MakeCameraView({"chase"}, scene, 4.0 / 3.0));
  Image image;
  drawer.ReadPixels(&image);
  const fs::path file = f.dir / "bench_frame.png";
  for (auto _ : state) WritePng(image, file);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PngWrite)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VideoEncode300Frames(benchmark::State& state) {
  Fixture& f = Shared();
  const auto context = CreateGlContext("osmesa");
  GlDrawer drawer(*context, kWidth, kHeight, 0);
  std::vector<Image> frames(30);
  for (size_t i = 0; i < frames.size(); ++i) {
    const Scene scene = f.builder.Build(i / kFps);
    drawer.Draw(scene, MakeCameraView({"chase"}, scene, 4.0 / 3.0));
    drawer.ReadPixels(&frames[i]);
  }
  for (auto _ : state) {
    VideoEncoder encoder;
    if (!encoder.Open(f.dir / "bench.mp4", kWidth, kHeight, kFps)) {
      state.SkipWithError(encoder.error().c_str());
      return;
    }
    for (int i = 0; i < 300; ++i) encoder.Write(frames[i % frames.size()]);
    if (!encoder.Finish()) state.SkipWithError(encoder.error().c_str());
  }
  state.SetItemsProcessed(300 * state.iterations());
}
BENCHMARK(BM_VideoEncode300Frames)->Unit(benchmark::kMillisecond)->UseRealTime();

// The whole 60 s run at 30 fps through RenderRunDirectory (1801 frames) with video and plots.
// with_frames 0: no PNG frames; 1: PNG frames too (the figure: <= 30 s on 2 cores).
void BM_Render60sRun(benchmark::State& state) {
  Fixture& f = Shared();
  RenderOptions options;
  options.frames = state.range(0) == 1;
  options.backend = Backend(state, 1);
  RenderReport report;
  for (auto _ : state) report = RenderRunDirectory(f.dir, f.world, options);
  if (!report.warnings.empty()) state.SkipWithError(report.warnings.front().c_str());
  state.counters["frames"] = report.frames;
  state.counters["wall_s"] = report.seconds_total;
  state.counters["scene_s"] = report.seconds_scene;
  state.counters["draw_s"] = report.seconds_draw;
  state.counters["readback_s"] = report.seconds_readback;
  state.counters["png_s"] = report.seconds_png;
  state.counters["encode_s"] = report.seconds_encode;
  state.counters["plots_s"] = report.seconds_plots;
  state.counters["plots"] = static_cast<double>(report.plots.size());
}
BENCHMARK(BM_Render60sRun)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"with_frames", "backend"})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace auvsim

BENCHMARK_MAIN();
