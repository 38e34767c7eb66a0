#include "render/render_run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>

#include "render/gl_context.h"
#include "render/image.h"
#include "render/plots.h"
#include "tests/support/run_fixture.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::map<std::string, std::string> Probe(const fs::path& video) {
  const std::string command =
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames -of default=noprint_wrappers=1 '" +
      video.string() + "'";
  std::map<std::string, std::string> fields;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return fields;
  char line[256];
  while (std::fgets(line, sizeof(line), pipe)) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    if (const auto eq = s.find('='); eq != std::string::npos)
      fields[s.substr(0, eq)] = s.substr(eq + 1);
  }
  pclose(pipe);
  return fields;
}

// A decodable image with more than one colour (PLplot wrote a figure, not an empty page).
void ExpectNonTrivialPng(const fs::path& file) {
  const Image image = ReadPng(file);
  EXPECT_GT(image.width, 100) << file;
  std::set<std::uint32_t> colors;
  for (size_t i = 0; i < image.rgb.size(); i += 3) {
    colors.insert(image.rgb[i] << 16 | image.rgb[i + 1] << 8 | image.rgb[i + 2]);
  }
  EXPECT_GT(colors.size(), 8u) << file;
}

int CountFrames(const fs::path& dir) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) n += entry.path().extension() == ".png";
  return n;
}

TEST(RenderRun, FrameCountRule) {
  EXPECT_EQ(FrameCount(60.0, 30.0), 1801);
  EXPECT_EQ(FrameCount(1.0, 10.0), 11);
  EXPECT_EQ(FrameCount(0.95, 10.0), 10);
  EXPECT_EQ(FrameCount(0.0, 30.0), 1);
  EXPECT_EQ(FrameCount(0.3, 10.0), 4);  // 0.3 * 10 = 2.9999999999999996 in doubles
}

TEST(RenderRun, WritesFramesVideoAndPlots) {
  const fs::path dir = testing::FreshTestDir();
  testing::WriteTestRun(dir, 3.0, 20.0);
  const World world = testing::MakeTestWorld();
  std::vector<std::string> log;
  RenderOptions options;
  options.log = [&log](const std::string& line) { log.push_back(line); };
  const RenderReport report = RenderRunDirectory(dir, world, options);

  EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
  EXPECT_EQ(report.frames, 31);  // 3 s at 10 fps
  EXPECT_THAT(report.gl_renderer, HasSubstr("llvmpipe"));
  ASSERT_FALSE(log.empty());
  EXPECT_THAT(log.front(), HasSubstr("llvmpipe"));
  EXPECT_EQ(CountFrames(dir / "frames"), 31);
  for (const char* name : {"frame_00000.png", "frame_00015.png", "frame_00030.png"}) {
    const Image frame = ReadPng(dir / "frames" / name);
    EXPECT_EQ(frame.width, 96);
    EXPECT_EQ(frame.height, 64);
  }

  ASSERT_EQ(report.video, dir / "video.mp4");
  const auto probe = Probe(report.video);
  EXPECT_EQ(probe.count("codec_name") ? probe.at("codec_name") : "", "h264");
  EXPECT_EQ(probe.count("width") ? probe.at("width") : "", "96");
  EXPECT_EQ(probe.count("height") ? probe.at("height") : "", "64");
  EXPECT_EQ(probe.count("nb_read_frames") ? probe.at("nb_read_frames") : "", "31");
  EXPECT_FALSE(fs::exists(dir / "video.mp4.ffmpeg.log"));

  // A constant-depth run: no depth profile.
  EXPECT_FALSE(fs::exists(dir / "plots" / "depth_profile.png"));
  for (const char* stem :
       {"top_view", "path_3d", "clearance", "states", "inputs", "tracking_error"}) {
    const fs::path png = dir / "plots" / (std::string(stem) + ".png");
    ASSERT_TRUE(fs::exists(png)) << png;
    ExpectNonTrivialPng(png);
    const fs::path svg = dir / "plots" / (std::string(stem) + ".svg");
    ASSERT_TRUE(fs::exists(svg)) << svg;
    EXPECT_GT(fs::file_size(svg), 1000u);
  }
  EXPECT_EQ(report.plots.size(), 12u);
}

TEST(RenderRun, RerenderAtLowerFpsRemovesStaleFrames) {
  const fs::path dir = testing::FreshTestDir();
  testing::WriteTestRun(dir, 2.0, 10.0);
  const World world = testing::MakeTestWorld();
  RenderOptions options;
  options.video = false;
  options.plots = false;
  EXPECT_EQ(RenderRunDirectory(dir, world, options).frames, 21);
  options.fps = 5.0;
  EXPECT_EQ(RenderRunDirectory(dir, world, options).frames, 11);
  EXPECT_EQ(CountFrames(dir / "frames"), 11);
}

TEST(RenderRun, MissingFfmpegIsAWarning) {
  const fs::path dir = testing::FreshTestDir();
  testing::WriteTestRun(dir, 1.0, 10.0);
  RenderOptions options;
  options.ffmpeg = "/nonexistent/ffmpeg";
  options.plots = false;
  const RenderReport report = RenderRunDirectory(dir, testing::MakeTestWorld(), options);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_THAT(report.warnings[0], HasSubstr("cannot start '/nonexistent/ffmpeg'"));
  EXPECT_TRUE(report.video.empty());
  EXPECT_EQ(CountFrames(dir / "frames"), 11);
}

TEST(RenderRun, FailingFfmpegIsAWarningWithItsStatus) {
  const fs::path dir = testing::FreshTestDir();
  testing::WriteTestRun(dir, 1.0, 10.0);
  RenderOptions options;
  options.ffmpeg = "false";  // exits 1 without reading: writes hit a closed pipe (no SIGPIPE)
  options.frames = false;
  options.plots = false;
  const RenderReport report = RenderRunDirectory(dir, testing::MakeTestWorld(), options);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_THAT(report.warnings[0], HasSubstr("exited with status 1"));
  EXPECT_TRUE(report.video.empty());
}

TEST(RenderRun, UnknownBackendGivesAClearError) {
  EXPECT_THAT([] { CreateGlContext("vulkan"); },
              ::testing::ThrowsMessage<GlContextError>(
                  HasSubstr("unknown GL backend 'vulkan' (available: auto, egl, osmesa)")));
  const fs::path dir = testing::FreshTestDir();
  testing::WriteTestRun(dir, 1.0, 10.0);
  RenderOptions options;
  options.backend = "vulkan";
  EXPECT_THROW(RenderRunDirectory(dir, testing::MakeTestWorld(), options), GlContextError);
  EXPECT_TRUE(fs::exists(dir / "plots" / "top_view.png"));  // plots come first
}

TEST(RenderRun, OddSizeIsRoundedForTheVideo) {
  const fs::path dir = testing::FreshTestDir();
  testing::WriteTestRun(dir, 0.5, 10.0);
  RenderOptions options;
  options.width = 97;
  options.height = 65;
  options.plots = false;
  const RenderReport report = RenderRunDirectory(dir, testing::MakeTestWorld(), options);
  EXPECT_EQ(report.width, 96);
  EXPECT_EQ(report.height, 64);
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_THAT(report.warnings[0], HasSubstr("even"));
  EXPECT_FALSE(report.video.empty());
}

TEST(Plots, ComparisonOverlaysRuns) {
  const fs::path a = testing::FreshTestDir("_a"), b = testing::FreshTestDir("_b");
  testing::WriteTestRun(a, 3.0, 10.0);
  testing::WriteTestRun(b, 2.0, 10.0);
  const World world = testing::MakeTestWorld();
  const RunRecord ra = ReadRunRecord(a), rb = ReadRunRecord(b);
  const auto files = WriteComparisonPlots({{"a", &ra, &world}, {"b", &rb, &world}}, a / "compare");
  EXPECT_EQ(files.size(), 6u);
  for (const fs::path& f : files) {
    if (f.extension() == ".png") ExpectNonTrivialPng(f);
  }
}

}  // namespace
}  // namespace auvsim
