// CompileWorld (engine/world/world.h): meshes resolved by the world-path rule and loaded; a mesh
// that cannot be found is a SpecError at its key with every place looked.

#include "engine/world/world.h"

#include <gtest/gtest.h>

#include <string>

namespace auvsim {
namespace {

const std::string kWorlds = std::string(AUVSIM_SOURCE_DIR) + "/worlds/";

TEST(CompileWorldTest, MeshPathsResolveBesideTheWorldFileAndBecomeAbsolute) {
  const World world = CompileWorld(LoadWorldString(
      "name: m\nobstacles:\n  - mesh: {file: ../assets/rock_a.obj, position: [10, 0, 5]}\n",
      kWorlds + "m.yaml"));
  ASSERT_EQ(world.meshes.size(), 1u);
  ASSERT_NE(world.meshes[0], nullptr);
  const std::string file = std::get<MeshSpec>(world.spec.obstacles[0]).file;
  EXPECT_EQ(file, std::string(AUVSIM_SOURCE_DIR) + "/assets/rock_a.obj");
}

TEST(CompileWorldTest, AMissingMeshIsASpecErrorNamingWhereItLooked) {
  const LoadedWorld loaded = LoadWorldString(
      "name: m\nobstacles:\n  - mesh: {file: nowhere/rock.obj, position: [10, 0, 5]}\n",
      kWorlds + "m.yaml");
  try {
    CompileWorld(loaded);
    FAIL() << "a missing mesh compiled";
  } catch (const SpecError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.key_path(), "obstacles[0].mesh.file");
    EXPECT_NE(message.find("m.yaml:3:"), std::string::npos) << message;
    EXPECT_NE(message.find(kWorlds + "nowhere/rock.obj"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace auvsim
