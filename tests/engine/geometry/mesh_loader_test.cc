// Mesh loading through assimp: merge, scale, and clear errors naming the file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/geometry/mesh_loader.h"

namespace auvsim {
namespace {

class MeshLoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("auvsim_mesh_loader_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path Write(const std::string& name, const std::string& text) {
    const auto path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }
  // Runs the loader expecting failure; returns the message.
  static std::string ErrorOf(const std::filesystem::path& path) {
    try {
      LoadTriangleMesh(path, Vec3::Ones());
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for " << path;
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(MeshLoaderTest, MergesObjectsAndAppliesScale) {
  const auto path = Write("two.obj",
                          "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                          "f 1 2 3\nf 1 2 4\n"
                          "o second\nv 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 1 1\nf 5 6 7 8\n");
  const auto mesh = LoadTriangleMesh(path, Vec3(2.0, 3.0, 4.0));
  EXPECT_EQ(mesh->triangles.size(), 4u);  // the quad is triangulated
  EXPECT_EQ(mesh->source, path.string());
  double max_x = 0, max_y = 0, max_z = 0;
  for (const Vec3& v : mesh->vertices) {
    max_x = std::max(max_x, v.x());
    max_y = std::max(max_y, v.y());
    max_z = std::max(max_z, v.z());
  }
  EXPECT_DOUBLE_EQ(max_x, 12.0);
  EXPECT_DOUBLE_EQ(max_y, 3.0);
  EXPECT_DOUBLE_EQ(max_z, 4.0);
  for (const auto& t : mesh->triangles)
    for (int i : t) EXPECT_LT(i, static_cast<int>(mesh->vertices.size()));
}

TEST_F(MeshLoaderTest, ReadsAsciiStl) {
  const auto path = Write("tri.stl",
                          "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                          "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  EXPECT_EQ(LoadTriangleMesh(path, Vec3::Ones())->triangles.size(), 1u);
}

TEST_F(MeshLoaderTest, MissingFileIsNamed) {
  const std::string msg = ErrorOf(dir_ / "nope.obj");
  EXPECT_NE(msg.find("nope.obj"), std::string::npos) << msg;
  EXPECT_NE(msg.find("file not found"), std::string::npos) << msg;
}

TEST_F(MeshLoaderTest, EmptyMeshIsRejected) {
  const auto path = Write("empty.obj", "# nothing but vertices\nv 0 0 0\nv 1 0 0\n");
  const std::string msg = ErrorOf(path);
  EXPECT_NE(msg.find("empty.obj"), std::string::npos) << msg;
  EXPECT_NE(msg.find("no triangles"), std::string::npos) << msg;
}

TEST_F(MeshLoaderTest, DegenerateMeshIsRejected) {
  const auto path = Write("flat.obj", "v 0 0 0\nv 1 1 1\nv 2 2 2\nv 3 3 3\nf 1 2 3\nf 2 3 4\n");
  const std::string msg = ErrorOf(path);
  EXPECT_NE(msg.find("flat.obj"), std::string::npos) << msg;
  EXPECT_NE(msg.find("degenerate"), std::string::npos) << msg;
  EXPECT_NE(msg.find("zero area"), std::string::npos) << msg;
}

TEST_F(MeshLoaderTest, UnreadableFileIsNamed) {
  const auto path = Write("garbage.ply", "this is not a ply file at all\n\x01\x02\x03");
  const std::string msg = ErrorOf(path);
  EXPECT_NE(msg.find("garbage.ply"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unreadable"), std::string::npos) << msg;
}

TEST_F(MeshLoaderTest, DirectoryIsNotAMesh) {
  const std::string msg = ErrorOf(dir_);
  EXPECT_NE(msg.find("not a regular file"), std::string::npos) << msg;
}

}  // namespace
}  // namespace auvsim
