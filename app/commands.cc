#include "app/commands.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/output_dir.h"
#include "app/run_world.h"
#include "engine/record/atomic_file.h"
#include "engine/record/run_schema.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"
#include "render/plots.h"
#include "render/render_run.h"
#include "render/run_report.h"

namespace auvsim {
namespace {

void PrintSummary(const RunMetrics& m, const std::filesystem::path& out_dir) {
  std::printf("%s: %s after %.2f s simulated in %.2f s wall (%.0fx real time)\n", m.world.c_str(),
              m.stop_reason.c_str(), m.sim_time_s, m.wall_time_s, m.real_time_factor());
  if (m.min_clearance_m) {
    std::printf("  clearance: min %.3f m at t = %.2f s, %d collision(s)\n", *m.min_clearance_m,
                m.min_clearance_at.t, m.collisions);
  }
  if (m.goal_reached) {
    std::printf("  goal: %s, final distance %.3f m\n", *m.goal_reached ? "reached" : "not reached",
                m.final_goal_distance_m.value_or(NAN));
  }
  if (m.tracking_error_mean_m) {
    std::printf("  tracking error after %.1f s: mean %.3f m, max %.3f m\n",
                m.tracking_window_start_s, *m.tracking_error_mean_m,
                m.tracking_error_max_m.value_or(NAN));
  }
  if (!m.fault.empty())
    std::printf("  FAULT at t = %.3f s: %s\n", *m.fault_time_s, m.fault.c_str());
  for (const ExpectationResult& e : m.expectations) {
    std::printf("  expect %-45s %-22s got %-12g %s\n", e.name.c_str(), e.expected.c_str(), e.actual,
                e.ok ? "ok" : "FAILED");
  }
  std::printf("  outputs in %s\n", out_dir.string().c_str());
}

RenderOptions RenderOptionsFrom(const CommandLine& cl) {
  RenderOptions options;
  options.width = cl.width;
  options.height = cl.height;
  options.fps = cl.fps;
  options.camera = cl.camera;
  options.frames = !cl.no_frames;
  options.video = !cl.no_video;
  options.plots = !cl.no_plots;
  if (!cl.quiet)
    options.log = [](const std::string& line) { std::printf("render: %s\n", line.c_str()); };
  return options;
}

// Renders a run directory, then writes its report page; returns false (after saying why on
// stderr) when either could not be made.
bool Render(const std::filesystem::path& run_dir, const World& world, const CommandLine& cl) {
  try {
    const RenderReport report = RenderRunDirectory(run_dir, world, RenderOptionsFrom(cl));
    for (const std::string& warning : report.warnings) {
      std::fprintf(stderr, "warning: %s\n", warning.c_str());
    }
    if (!cl.quiet) {
      std::printf("  rendered %d frame(s) %dx%d at %.0f fps in %.1f s%s, %zu plot file(s)\n",
                  report.frames, report.width, report.height, report.fps, report.seconds_total,
                  report.video.empty() ? "" : (", " + report.video.string()).c_str(),
                  report.plots.size());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: rendering failed: %s\n", e.what());
    return false;
  }
  try {
    const std::filesystem::path page = WriteRunReport(run_dir, world);
    if (!cl.quiet) std::printf("  report: %s\n", page.string().c_str());
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "warning: report failed: %s\n", e.what());
    return false;
  }
}

World LoadRunWorld(const std::filesystem::path& run_dir) {
  return CompileWorld(LoadWorldFile(run_dir / run_schema::kResolvedWorldFile));
}

}  // namespace

int RunCommand(const CommandLine& cl, const std::atomic<bool>& stop_requested) {
  // Validate everything before touching the output folder: a bad world writes nothing.
  const LoadedWorld loaded = LoadWorldFile(cl.positional[0], cl.overrides);
  const World world = CompileWorld(loaded);
  const std::filesystem::path out_dir =
      cl.out ? std::filesystem::path(*cl.out) : std::filesystem::path("runs") / world.spec.name;
  try {
    PrepareOutputDirectory(out_dir);
    WriteFileAtomically(out_dir / run_schema::kResolvedWorldFile, WriteWorldYaml(world.spec));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }

  RunOptions options;
  options.out_dir = out_dir;
  options.progress = cl.quiet ? ProgressMode::kQuiet : ProgressMode::kAuto;
  options.stop_requested = &stop_requested;
  const RunResult result = RunWorld(world, options);
  if (!cl.quiet) PrintSummary(result.metrics, out_dir);
  // A run stopped by the user is not rendered: they asked for it to end.
  if (!cl.no_render && world.spec.render.enabled && result.exit_code != kExitInterrupted) {
    Render(out_dir, world, cl);
  }
  return result.exit_code;
}

int RenderCommand(const CommandLine& cl) {
  const std::filesystem::path run_dir = cl.positional[0];
  const World world = LoadRunWorld(run_dir);
  return Render(run_dir, world, cl) ? kExitOk : kExitInternalFailure;
}

int ReportCommand(const CommandLine& cl) {
  const std::filesystem::path run_dir = cl.positional[0];
  const World world = LoadRunWorld(run_dir);
  try {
    const std::filesystem::path page = WriteRunReport(run_dir, world);
    if (!cl.quiet) std::printf("wrote %s\n", page.string().c_str());
    return kExitOk;
  } catch (const ReportError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
}

int PlotCommand(const CommandLine& cl) {
  std::vector<std::filesystem::path> run_dirs(cl.positional.begin(), cl.positional.end());
  for (const auto& dir : run_dirs) LoadRunWorld(dir);  // bad run folders are input errors
  const std::filesystem::path out = cl.out ? std::filesystem::path(*cl.out) : "plots";
  const auto files = PlotRuns(run_dirs, out);
  if (!cl.quiet) std::printf("wrote %zu plot file(s) into %s\n", files.size(), out.c_str());
  return kExitOk;
}

int CheckCommand(const CommandLine& cl) {
  const LoadedWorld loaded = LoadWorldFile(cl.positional[0], cl.overrides);
  const World world = CompileWorld(loaded);
  if (!cl.quiet) {
    std::printf("%s: ok (%s, %zu obstacle(s), %.1f s, controller %s)\n", cl.positional[0].c_str(),
                world.spec.name.c_str(), world.spec.obstacles.size(), world.spec.mission.duration,
                world.spec.controller.kind.c_str());
  }
  return 0;
}

}  // namespace auvsim
