// Golden-image tests: two tiny deterministic scenes rendered with llvmpipe through each GL backend
// (EGL surfaceless and OSMesa) and compared with tests/render/golden/*.png: small_scene (a
// fixed camera on the lit meshes, no overlay) and chase_scene (the chase camera with the overlay:
// text, clearance gauge, attitude indicator; the seabed grid, obstacles, trail, plan, shells).
//
// Tolerance: a pixel is "bad" when any channel differs by more than kChannelTolerance (6/255);
// the test fails when more than kBadPixelBudget (1%) of the pixels are bad. Output was
// bit-identical across runs and LP_NUM_THREADS settings on Mesa 22.3.6 (llvmpipe, LLVM 15);
// the slack absorbs rasterizer changes across Mesa/LLVM versions.
// On failure the actual and diff images are written to <build>/render_test_out/golden/.
// Regenerate after an intended change: AUVSIM_UPDATE_GOLDEN=1 ./render_tests
//   --gtest_filter='GoldenImage.*' (writes into the source tree; review the PNGs before
//   committing).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "render/camera.h"
#include "render/gl_context.h"
#include "render/gl_drawer.h"
#include "render/image.h"
#include "render/scene.h"
#include "tests/support/run_fixture.h"

namespace auvsim {
namespace {

constexpr int kChannelTolerance = 6;
constexpr double kBadPixelBudget = 0.01;

struct GoldenScene {
  std::string name;  // tests/render/golden/<name>.png
  CameraSettings camera;
  int width = 96, height = 64;
  bool overlay = false;
};

const GoldenScene kSmallScene{"small_scene", {"fixed", Vec3(1.6, -2.2, 4.3), Vec3(3.6, 0.4, 5.1)}};
const GoldenScene kChaseScene{"chase_scene", {"chase"}, 320, 240, /*overlay=*/true};

Image RenderGoldenScene(const std::filesystem::path& dir, const GoldenScene& golden,
                        const std::string& backend = "osmesa") {
  testing::WriteTestRun(dir, 4.0, 10.0);
  const World world = testing::MakeTestWorld();
  const RunRecord record = ReadRunRecord(dir);
  SceneOptions options;
  options.overlay = golden.overlay;
  const SceneBuilder builder(world, record, options);
  const Scene scene = builder.Build(2.0);
  const CameraView view =
      MakeCameraView(golden.camera, scene, static_cast<double>(golden.width) / golden.height);
  const auto context = CreateGlContext(backend);
  GlDrawer drawer(*context, golden.width, golden.height, /*msaa_samples=*/0);  // the default
  drawer.Draw(scene, view);
  Image image;
  drawer.ReadPixels(&image);
  return image;
}

Image RenderSmallScene(const std::filesystem::path& dir, bool overlay) {
  GoldenScene scene = kSmallScene;
  scene.overlay = overlay;
  return RenderGoldenScene(dir, scene);
}

void ExpectMatchesGolden(const GoldenScene& scene, const std::string& backend) {
  const auto dir = testing::FreshTestDir();
  const Image actual = RenderGoldenScene(dir, scene, backend);
  const std::filesystem::path golden =
      std::filesystem::path(AUVSIM_SOURCE_DIR) / ("tests/render/golden/" + scene.name + ".png");
  if (const char* update = std::getenv("AUVSIM_UPDATE_GOLDEN");
      update && *update == '1' && backend == "osmesa") {
    WritePng(actual, golden);
    GTEST_SKIP() << "golden image regenerated: " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden))
      << golden << " is missing; generate it with AUVSIM_UPDATE_GOLDEN=1";
  const Image expected = ReadPng(golden);
  ASSERT_EQ(actual.width, expected.width);
  ASSERT_EQ(actual.height, expected.height);

  Image diff = actual;
  int bad = 0, worst = 0;
  for (size_t i = 0; i < actual.rgb.size(); i += 3) {
    int delta = 0;
    for (int c = 0; c < 3; ++c)
      delta = std::max(delta, std::abs(actual.rgb[i + c] - expected.rgb[i + c]));
    worst = std::max(worst, delta);
    const bool is_bad = delta > kChannelTolerance;
    bad += is_bad;
    diff.rgb[i] = is_bad ? 255 : static_cast<std::uint8_t>(delta * 8 > 255 ? 255 : delta * 8);
    diff.rgb[i + 1] = 0;
    diff.rgb[i + 2] = 0;
  }
  const double bad_fraction = static_cast<double>(bad) / (actual.width * actual.height);
  if (bad_fraction > kBadPixelBudget) {
    const auto out = std::filesystem::path(AUVSIM_BINARY_DIR) / "render_test_out/golden";
    std::filesystem::create_directories(out);
    WritePng(actual, out / (scene.name + "." + backend + ".actual.png"));
    WritePng(diff, out / (scene.name + "." + backend + ".diff.png"));
    ADD_FAILURE() << scene.name << " on " << backend << ": " << bad << " bad pixels ("
                  << 100 * bad_fraction << "% > " << 100 * kBadPixelBudget
                  << "%), worst channel delta " << worst << "; actual and diff written to " << out;
  }
}

TEST(GoldenImage, SmallSceneMatchesReferenceOnOsMesa) {
  ExpectMatchesGolden(kSmallScene, "osmesa");
}
TEST(GoldenImage, SmallSceneMatchesReferenceOnEgl) { ExpectMatchesGolden(kSmallScene, "egl"); }
TEST(GoldenImage, ChaseSceneMatchesReferenceOnOsMesa) {
  ExpectMatchesGolden(kChaseScene, "osmesa");
}
TEST(GoldenImage, ChaseSceneMatchesReferenceOnEgl) { ExpectMatchesGolden(kChaseScene, "egl"); }

// The golden scene must show something: the yellow hull in front of the water.
TEST(GoldenImage, SmallSceneShowsTheVehicle) {
  const Image image = RenderSmallScene(testing::FreshTestDir(), /*overlay=*/false);
  int yellowish = 0;
  for (size_t i = 0; i < image.rgb.size(); i += 3) {
    const int r = image.rgb[i], g = image.rgb[i + 1], b = image.rgb[i + 2];
    yellowish += r > 90 && g > 70 && b < g / 2 + 20;
  }
  EXPECT_GT(yellowish, 20) << "vehicle hull not visible";
}

// The chase camera frames the hull in the middle, below the centre, leaving the upper part of
// the frame to what lies ahead.
TEST(GoldenImage, ChaseSceneShowsTheVehicleBelowTheCentre) {
  GoldenScene scene = kChaseScene;
  scene.overlay = false;  // the attitude indicator's vehicle symbol is yellow too
  const Image image = RenderGoldenScene(testing::FreshTestDir(), scene);
  double sum_x = 0, sum_y = 0;
  int yellowish = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const int r = image.Pixel(x, y)[0], g = image.Pixel(x, y)[1], b = image.Pixel(x, y)[2];
      if (r > 90 && g > 70 && b < g / 2 + 20) {
        ++yellowish;
        sum_x += x;
        sum_y += y;
      }
    }
  }
  ASSERT_GT(yellowish, 30) << "vehicle hull not visible";
  EXPECT_NEAR(sum_x / yellowish, 0.5 * image.width, 0.1 * image.width);
  EXPECT_GT(sum_y / yellowish, 0.55 * image.height);
  EXPECT_LT(sum_y / yellowish, 0.85 * image.height);
}

// The text overlay (4 lines and the clearance gauge, 11 font units apart from y = 4, 1 pixel
// per unit at this size) changes the top rows and nothing below them.
TEST(GoldenImage, OverlayTextAppearsTopLeft) {
  const auto dir = testing::FreshTestDir();
  const Image plain = RenderSmallScene(dir, false), text = RenderSmallScene(dir, true);
  int changed_text_rows = 0, changed_elsewhere = 0;
  for (int y = 0; y < plain.height; ++y) {
    for (int x = 0; x < plain.width; ++x) {
      const bool changed = std::abs(plain.Pixel(x, y)[0] - text.Pixel(x, y)[0]) > 40;
      (y < 57 ? changed_text_rows : changed_elsewhere) += changed;
    }
  }
  EXPECT_GT(changed_text_rows, 100);
  EXPECT_EQ(changed_elsewhere, 0);
}

}  // namespace
}  // namespace auvsim
