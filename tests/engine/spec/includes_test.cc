// `include:` merge semantics, relative paths, cycles, on real temporary files.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

class IncludeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("auvsim_include_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "base");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    std::ofstream(file) << text;
    return file;
  }

  fs::path dir_;
};

TEST_F(IncludeTest, MapsMergeKeyByKeyListsAndScalarsAreReplaced) {
  Write("base/vehicle.yaml",
        "vehicle:\n  initial: {x: 1, y: 2}\n  actuation: {thrust: {max: 5, rate: 2}}\n"
        "obstacles:\n  - ellipsoid: {position: [50, 0, 0]}\n  - ellipsoid: {position: [60, 0, 0]}\n"
        "mission: {duration: 10}\n");
  Write("base/later.yaml", "mission: {duration: 20, stop_at_goal: false}\n");
  const fs::path world = Write("world.yaml",
                               "include: [base/vehicle.yaml, base/later.yaml]\n"
                               "vehicle:\n  initial: {y: 7}\n  actuation: {thrust: {max: 6}}\n"
                               "obstacles:\n  - cylinder: {position: [30, 0, 0]}\n");
  const LoadedWorld w = LoadWorldFile(world);
  EXPECT_EQ(w.spec.vehicle.initial.x, 1.0);  // from the include
  EXPECT_EQ(w.spec.vehicle.initial.y, 7.0);  // overridden
  EXPECT_EQ(w.spec.vehicle.actuation.thrust.max, 6.0);
  EXPECT_EQ(w.spec.vehicle.actuation.thrust.rate, 2.0);
  ASSERT_EQ(w.spec.obstacles.size(), 1u);  // the list is replaced, not appended to
  EXPECT_TRUE(std::holds_alternative<CylinderSpec>(w.spec.obstacles[0]));
  EXPECT_EQ(w.spec.mission.duration, 20.0);  // later include wins over earlier
  EXPECT_FALSE(w.spec.mission.stop_at_goal);
  EXPECT_EQ(w.spec.include, (std::vector<std::string>{"base/vehicle.yaml", "base/later.yaml"}));
  // Locations point into the file that supplied each value.
  EXPECT_EQ(w.locations.Find("vehicle.initial.x").file, (dir_ / "base/vehicle.yaml").string());
  EXPECT_EQ(w.locations.Find("vehicle.initial.y").file, world.string());
}

TEST_F(IncludeTest, SingleStringNestedIncludesResolveRelativeToTheirFile) {
  Write("base/inner.yaml", "render: {width: 320}\n");
  Write("base/outer.yaml", "include: inner.yaml\nrender: {height: 240}\n");
  const LoadedWorld w = LoadWorldFile(Write("world.yaml", "include: base/outer.yaml\n"));
  EXPECT_EQ(w.spec.render.width, 320);
  EXPECT_EQ(w.spec.render.height, 240);
  EXPECT_EQ(w.spec.include, std::vector<std::string>{"base/outer.yaml"});
}

TEST_F(IncludeTest, ErrorsInAnIncludedFileNameThatFile) {
  Write("base/bad.yaml", "render:\n  widht: 320\n");
  try {
    LoadWorldFile(Write("world.yaml", "include: base/bad.yaml\n"));
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind((dir_ / "base/bad.yaml").string() + ":2:3: render.widht:", 0),
        0u)
        << e.what();
  }
}

TEST_F(IncludeTest, CycleIsReportedAtTheIncludeEntry) {
  Write("a.yaml", "include: [b.yaml]\n");
  Write("b.yaml", "name: b\ninclude:\n  - a.yaml\n");
  try {
    LoadWorldFile(dir_ / "a.yaml");
    FAIL();
  } catch (const SpecError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind((dir_ / "b.yaml").string() + ":3:5: include[0]: expected an include "
                                                         "that does not lead back to itself",
                            0),
              0u)
        << message;
    EXPECT_NE(message.find("got 'a.yaml' (cycle: a.yaml -> b.yaml -> a.yaml)"), std::string::npos)
        << message;
  }
}

TEST_F(IncludeTest, SelfIncludeIsACycle) {
  EXPECT_THROW(LoadWorldFile(Write("self.yaml", "include: self.yaml\n")), SpecError);
}

TEST_F(IncludeTest, TheSameFileMayBeIncludedTwice) {
  Write("base/common.yaml", "physics: {rate: 100}\n");
  Write("base/x.yaml", "include: common.yaml\n");
  const LoadedWorld w =
      LoadWorldFile(Write("world.yaml", "include: [base/common.yaml, base/x.yaml]\n"));
  EXPECT_EQ(w.spec.physics.rate, 100.0);
}

TEST_F(IncludeTest, EmptyIncludedFileIsAnError) {
  Write("base/empty.yaml", "");
  try {
    LoadWorldFile(Write("world.yaml", "include: base/empty.yaml\n"));
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_NE(
        std::string(e.what()).find("expected a map of world keys in an included file, got null"),
        std::string::npos)
        << e.what();
  }
}

// A device would never end (/dev/zero) or block (a FIFO): refuse anything but regular files.
TEST_F(IncludeTest, DevicesAreRefusedNotRead) {
  try {
    LoadWorldFile(Write("world.yaml", "include: /dev/zero\n"));
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("world.yaml:1:10: include: expected a readable YAML file "
                                         "to include, got '/dev/zero' (not a regular file)"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(IncludeTest, StringWorldsResolveIncludesAgainstBaseDir) {
  Write("base/r.yaml", "render: {fps: 12}\n");
  const LoadedWorld w = LoadWorldString("include: base/r.yaml\n", "inline.yaml", {}, dir_);
  EXPECT_EQ(w.spec.render.fps, 12.0);
}

TEST_F(IncludeTest, OverridesApplyAfterIncludes) {
  Write("base/r.yaml", "render: {fps: 12, width: 320}\n");
  const LoadedWorld w = LoadWorldFile(
      Write("world.yaml", "include: base/r.yaml\nrender: {fps: 15}\n"), {"render.fps=24"});
  EXPECT_EQ(w.spec.render.fps, 24.0);
  EXPECT_EQ(w.spec.render.width, 320);
}

TEST(ShippedFragments, EveryWorldsBaseFileLoads) {
  const fs::path base = fs::path(AUVSIM_SOURCE_DIR) / "worlds" / "base";
  int loaded = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(base)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(LoadWorldFile(entry.path()));
    ++loaded;
  }
  EXPECT_GT(loaded, 0);
}

}  // namespace
}  // namespace auvsim
