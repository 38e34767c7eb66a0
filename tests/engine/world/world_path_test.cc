// The one path rule for files a world names (engine/world/world_path.h).

#include "engine/world/world_path.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/support/run_fixture.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

class WorldPathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test: ctest runs the tests of this fixture in parallel.
    dir_ = testing::FreshTestDir();
    fs::create_directories(dir_ / "worlds");
    world_file_ = dir_ / "worlds" / "w.yaml";
    std::ofstream(world_file_) << "name: w\n";
    std::ofstream(dir_ / "worlds" / "beside.obj") << "v 0 0 0\n";
    previous_ = fs::current_path();
    fs::current_path(dir_);
    std::ofstream(dir_ / "here.obj") << "v 0 0 0\n";
  }
  void TearDown() override {
    fs::current_path(previous_);
    fs::remove_all(dir_);
  }
  fs::path dir_, world_file_, previous_;
};

TEST_F(WorldPathTest, BesideTheWorldFileFirstThenTheCurrentDirectory) {
  EXPECT_EQ(ResolveWorldRelativePath("beside.obj", world_file_), dir_ / "worlds" / "beside.obj");
  EXPECT_EQ(ResolveWorldRelativePath("here.obj", world_file_), dir_ / "here.obj");
  // Normalised: a path through '..' comes back without it.
  EXPECT_EQ(ResolveWorldRelativePath("../worlds/beside.obj", world_file_),
            dir_ / "worlds" / "beside.obj");
  EXPECT_EQ(ResolveWorldRelativePath((dir_ / "here.obj").string(), world_file_), dir_ / "here.obj");
}

TEST_F(WorldPathTest, AMissingFileNamesEveryPlaceLooked) {
  try {
    ResolveWorldRelativePath("rock.obj", world_file_);
    FAIL() << "a missing file was found";
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'rock.obj' not found"), std::string::npos) << message;
    EXPECT_NE(message.find((dir_ / "worlds" / "rock.obj").string()), std::string::npos) << message;
    EXPECT_NE(message.find((dir_ / "rock.obj").string()), std::string::npos) << message;
  }
  // A folder is not a file.
  EXPECT_THROW(ResolveWorldRelativePath("worlds", world_file_), std::runtime_error);
}

}  // namespace
}  // namespace auvsim
