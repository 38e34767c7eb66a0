// Render throughput at 640x480 on a showcase-like scene (vehicle, six obstacles, seabed, trail,
// plan, constraint shells, overlay), plus the cost of each output stage and a whole 60 s run's
// video at 30 fps (1801 frames). Figures only; nothing is asserted.
//
//   build-render/bench/render_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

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

// A 60 s weaving run at 1.5 m/s recorded at 20 Hz with a plan and shells every row.
fs::path WriteShowcaseRun() {
  const fs::path dir = fs::temp_directory_path() / "auvsim_render_bench";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream trajectory(dir / "trajectory.csv"), plan(dir / "plan.csv"),
      constraints(dir / "constraints.csv");
  trajectory << "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,thrust,rudder,stern,clearance_m\n";
  plan << "t,stage,x,y,z\n";
  constraints << CsvHeader(run_schema::kConstraintColumns);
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
                << (nearest % 2 ? 3.0 : -3.0) << ",6,3.8,2.8,2.8\n";
  }
  return dir;
}

struct Fixture {
  World world = ShowcaseWorld();
  fs::path dir = WriteShowcaseRun();
  RunRecord record = ReadRunRecord(dir);
  SceneBuilder builder{world, record};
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

void BM_TopViewDraw(benchmark::State& state) {
  Fixture& f = Shared();
  const auto context = CreateGlContext("osmesa");
  GlDrawer drawer(*context, kWidth, kHeight, 0);
  Image image;
  int frame = 0;
  for (auto _ : state) {
    const Scene scene = f.builder.Build(std::fmod(frame++ / kFps, kDuration));
    drawer.Draw(scene, MakeCameraView({"top"}, scene, 4.0 / 3.0));
    drawer.ReadPixels(&image);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TopViewDraw)->Unit(benchmark::kMillisecond)->UseRealTime();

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

// The whole 60 s run at 30 fps through RenderRunDirectory (1801 frames). with_frames 0: video
// only; 1: video + PNG frames.
void BM_Render60sRun(benchmark::State& state) {
  Fixture& f = Shared();
  RenderOptions options;
  options.plots = false;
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
