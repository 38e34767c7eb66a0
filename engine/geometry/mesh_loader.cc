#include "engine/geometry/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <Eigen/Geometry>

#include <assimp/Importer.hpp>
#include <fstream>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace auvsim {
namespace {

[[noreturn]] void Fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error("mesh '" + path.string() + "': " + what);
}

void AppendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                TriangleMesh* out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int base = static_cast<int>(out->vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out->vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left by triangulation
      out->triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                base + static_cast<int>(face.mIndices[1]),
                                base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    AppendNode(scene, *node.mChildren[c], transform, out);
}

}  // namespace

std::shared_ptr<const TriangleMesh> LoadTriangleMesh(const std::filesystem::path& path,
                                                     const Vec3& scale) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) Fail(path, "file not found");
  if (!std::filesystem::is_regular_file(path, ec)) Fail(path, "not a regular file");
  if (!std::ifstream(path).good()) Fail(path, "file cannot be opened for reading");
  if (!(scale.array() > 0.0).all() || !scale.allFinite())
    Fail(path, "scale must be positive and finite in every axis");

  Assimp::Importer importer;
  // No primitive-type filtering: a file without faces must read as "no triangles", not fail;
  // points and lines are skipped while merging.
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr)
    Fail(path, std::string("unreadable (assimp: ") + importer.GetErrorString() + ")");

  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = path.string();
  AppendNode(*scene, *scene->mRootNode, aiMatrix4x4(), mesh.get());
  if (mesh->triangles.empty()) Fail(path, "contains no triangles");
  for (Vec3& v : mesh->vertices) {
    if (!v.allFinite()) Fail(path, "has a vertex with a non-finite coordinate");
    v = v.cwiseProduct(scale);
  }
  // A triangle is degenerate when its area is negligible next to its longest edge squared.
  bool any_area = false;
  for (const auto& t : mesh->triangles) {
    const Vec3 e1 = mesh->vertices[t[1]] - mesh->vertices[t[0]];
    const Vec3 e2 = mesh->vertices[t[2]] - mesh->vertices[t[0]];
    const double longest = std::max({e1.squaredNorm(), e2.squaredNorm(), (e2 - e1).squaredNorm()});
    if (e1.cross(e2).norm() > 1e-12 * longest && longest > 0.0) {
      any_area = true;
      break;
    }
  }
  if (!any_area)
    Fail(path, "is degenerate: all " + std::to_string(mesh->triangles.size()) +
                   " triangles have zero area");
  return mesh;
}

}  // namespace auvsim
