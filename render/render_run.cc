#include "render/render_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "engine/record/run_record.h"
#include "render/camera.h"
#include "render/gl_context.h"
#include "render/gl_drawer.h"
#include "render/plots.h"
#include "render/png_writer_pool.h"
#include "render/video_encoder.h"

namespace auvsim {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string FrameName(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%05d.png", index);
  return name;
}

// A re-render at another fps must not leave frames of the previous one behind.
void RemoveOldFrames(const std::filesystem::path& frames_dir) {
  if (!std::filesystem::exists(frames_dir)) return;
  for (const auto& entry : std::filesystem::directory_iterator(frames_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png") {
      std::filesystem::remove(entry.path());
    }
  }
}

}  // namespace

int FrameCount(double duration, double fps) {
  if (!(duration >= 0.0) || !(fps > 0.0)) return 0;
  return static_cast<int>(std::floor(duration * fps + 1e-9)) + 1;
}

RenderReport RenderRunDirectory(const std::filesystem::path& run_dir, const World& world,
                                const RenderOptions& options) {
  const Clock::time_point start = Clock::now();
  const auto log = [&options](const std::string& line) {
    if (options.log) options.log(line);
  };
  const RenderSpec& spec = world.spec.render;
  RenderReport report;
  report.width = options.width.value_or(spec.width);
  report.height = options.height.value_or(spec.height);
  report.fps = options.fps.value_or(spec.fps);
  CameraSettings camera{options.camera.value_or(spec.camera),
                        options.camera_position.value_or(spec.camera_position),
                        options.camera_target.value_or(spec.camera_target)};
  CheckCameraMode(camera.mode);
  if (report.width < 2 || report.height < 2 || report.width > 8192 || report.height > 8192) {
    throw std::invalid_argument("render: frame size " + std::to_string(report.width) + "x" +
                                std::to_string(report.height) + " outside 2..8192");
  }
  if (!(report.fps > 0.0) || report.fps > 1000.0) {
    throw std::invalid_argument("render: fps " + std::to_string(report.fps) + " outside (0, 1000]");
  }
  const bool want_frames = options.frames && spec.frames;
  const bool want_video = options.video && spec.video;
  const bool want_plots = options.plots && spec.plots;
  if (want_video && (report.width % 2 || report.height % 2)) {
    report.warnings.push_back("render: " + std::to_string(report.width) + "x" +
                              std::to_string(report.height) +
                              " rounded down to even dimensions for the yuv420p video");
    report.width -= report.width % 2;
    report.height -= report.height % 2;
  }

  const RunRecord record = ReadRunRecord(run_dir);

  if (want_plots) {
    const Clock::time_point plots_start = Clock::now();
    try {
      report.plots = WriteRunPlots(record, world, run_dir / "plots");
    } catch (const std::exception& e) {
      report.warnings.push_back(std::string("plots: ") + e.what());
    }
    report.seconds_plots = SecondsSince(plots_start);
  }

  if (want_frames || want_video) {
    std::string fallback_note;
    const std::unique_ptr<GlContext> context =
        CreateGlContext(options.backend.value_or(spec.backend), &fallback_note);
    if (!fallback_note.empty()) log(fallback_note);
    report.gl_backend = context->backend();
    report.gl_version = context->version();
    report.gl_renderer = context->renderer();
    log("GL " + report.gl_version + " on " + report.gl_renderer + " (" + context->backend() + ")");
    GlDrawer drawer(*context, report.width, report.height, options.msaa_samples);
    const SceneBuilder builder(world, record, options.scene);

    const std::filesystem::path frames_dir = run_dir / "frames";
    std::optional<PngWriterPool> png_writer;
    if (want_frames) {
      std::filesystem::create_directories(frames_dir);
      RemoveOldFrames(frames_dir);
      png_writer.emplace();
    }
    VideoEncoder encoder;
    const std::filesystem::path video_file = run_dir / "video.mp4";
    if (want_video) {
      if (!encoder.Open(video_file, report.width, report.height, report.fps, options.ffmpeg)) {
        report.warnings.push_back(encoder.error() + "; frames and plots are still written");
      }
    }

    const TrajectoryRecord& trajectory = record.trajectory;
    const int frame_count = FrameCount(trajectory.Duration(), report.fps);
    const double aspect = static_cast<double>(report.width) / report.height;
    Image image;
    for (int i = 0; i < frame_count; ++i) {
      const double t = trajectory.start() + i / report.fps;
      Clock::time_point phase = Clock::now();
      const Scene scene = builder.Build(t);
      const CameraView view = MakeCameraView(camera, scene, aspect);
      report.seconds_scene += SecondsSince(phase);
      phase = Clock::now();
      drawer.Draw(scene, view);
      report.seconds_draw += SecondsSince(phase);
      phase = Clock::now();
      drawer.ReadPixels(&image);
      report.seconds_readback += SecondsSince(phase);
      if (encoder.is_open()) {
        phase = Clock::now();
        encoder.Write(image);  // a failure shows up in Finish()
        report.seconds_encode += SecondsSince(phase);
      }
      if (png_writer) png_writer->Submit(image, frames_dir / FrameName(i));
      ++report.frames;
      if ((i + 1) % 300 == 0)
        log("rendered " + std::to_string(i + 1) + "/" + std::to_string(frame_count) + " frames");
    }
    if (png_writer) {
      if (const std::string error = png_writer->Finish(); !error.empty()) {
        throw std::runtime_error("frames: " + error);
      }
      report.seconds_png = png_writer->seconds_writing();
    }
    if (encoder.is_open()) {
      const Clock::time_point phase = Clock::now();
      if (encoder.Finish()) {
        report.video = video_file;
      } else {
        report.warnings.push_back(encoder.error() + "; frames and plots are still written");
      }
      report.seconds_encode += SecondsSince(phase);
    }
  }
  report.seconds_total = SecondsSince(start);
  for (const std::string& w : report.warnings) log("warning: " + w);
  return report;
}

}  // namespace auvsim
