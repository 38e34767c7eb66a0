#pragma once
// Rendering a finished run directory: PNG frames, an H.264 video and the plots. Called by
// `auvsim run` after the simulation and by `auvsim render RUNDIR` / `auvsim plot RUNDIR...`.
//
// Frames are sampled from the recorded trajectory at the video rate (linear interpolation
// between rows), independent of the physics and control rates. Frame i shows time
// t0 + i / fps for i = 0 .. FrameCount(duration, fps) - 1, with FrameCount = floor(duration *
// fps) + 1, so a 60 s run at 30 fps has 1801 frames, the first at t0 and the last at t0 + 60 s.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/world/world.h"
#include "render/scene.h"

namespace auvsim {

struct RenderOptions {
  // Overrides of world.render (unset = take the world's value).
  std::optional<int> width, height;
  std::optional<double> fps;
  std::optional<std::string> camera;
  std::optional<Vec3> camera_position, camera_target;
  // Each output is produced only if both this flag and the world's render.<flag> are true.
  bool frames = true;
  bool video = true;
  bool plots = true;
  std::optional<std::string> backend;  // GL context: "auto", or one of GlContextBackends()
  std::string ffmpeg = "ffmpeg";       // command (PATH lookup) or path
  // Multisampling smooths edges but costs ~2.5x draw time on llvmpipe at 640x480; off by default.
  int msaa_samples = 0;
  SceneOptions scene;
  // Receives progress lines and the GL version/renderer; null = silent.
  std::function<void(const std::string&)> log;
};

struct RenderReport {
  int frames = 0;  // frames rendered (written as PNG and/or encoded)
  int width = 0, height = 0;
  double fps = 0.0;
  double seconds_scene = 0.0;     // building abstract scenes
  double seconds_draw = 0.0;      // GL drawing, until glFinish
  double seconds_readback = 0.0;  // glReadPixels + row flip
  double seconds_png = 0.0;       // PNG encoding + writing, summed over the worker threads
  double seconds_encode = 0.0;    // piping to ffmpeg and waiting for it to finish
  double seconds_plots = 0.0;
  double seconds_total = 0.0;  // wall time of the whole call
  std::string gl_version, gl_renderer;
  // The context's backend: egl or osmesa (what "auto" chose).
  std::string gl_backend;
  std::filesystem::path video;               // empty when no video was written
  std::vector<std::filesystem::path> plots;  // files written
  std::vector<std::string> warnings;         // ffmpeg missing/failing, plot errors, size fixes
};

// floor(duration * fps) + 1 (with a tolerance of 1e-9 frames against rounding).
int FrameCount(double duration, double fps);

// Writes run_dir/frames/frame_00000.png ..., run_dir/video.mp4 and run_dir/plots/*.{png,svg}.
// Throws CsvError for malformed run files, GlContextError when no GL context can be made (after
// the plots are written), std::invalid_argument for bad options. ffmpeg problems and plot
// failures become warnings.
RenderReport RenderRunDirectory(const std::filesystem::path& run_dir, const World& world,
                                const RenderOptions& options = {});

}  // namespace auvsim
