#include "engine/world/world.h"

#include <exception>
#include <string>

#include "engine/geometry/mesh_loader.h"

namespace auvsim {
namespace {

// A mesh path is looked up beside the world file first, then from the current directory.
// The resolved world keeps the absolute path so world.resolved.yaml loads from anywhere.
std::filesystem::path ResolveMeshPath(const std::string& file,
                                      const std::filesystem::path& world_file) {
  const std::filesystem::path path(file);
  if (path.is_absolute()) return path;
  const std::filesystem::path beside = world_file.parent_path() / path;
  if (!world_file.empty() && std::filesystem::exists(beside)) {
    return std::filesystem::absolute(beside).lexically_normal();
  }
  return std::filesystem::absolute(path).lexically_normal();
}

}  // namespace

World CompileWorld(const LoadedWorld& loaded) {
  World world;
  world.spec = loaded.spec;
  world.file = loaded.file;
  world.reference = Reference(world.spec.mission.reference);
  world.meshes.resize(world.spec.obstacles.size());
  for (size_t i = 0; i < world.spec.obstacles.size(); ++i) {
    auto* mesh = std::get_if<MeshSpec>(&world.spec.obstacles[i]);
    if (mesh == nullptr) continue;
    const std::string key = "obstacles[" + std::to_string(i) + "].mesh.file";
    const std::filesystem::path path = ResolveMeshPath(mesh->file, loaded.file);
    try {
      world.meshes[i] = LoadTriangleMesh(path, mesh->scale);
    } catch (const std::exception& e) {
      throw SpecError(loaded.locations.Find(key), key,
                      std::string("expected a readable, non-empty mesh, got ") + e.what());
    }
    mesh->file = path.string();
  }
  return world;
}

}  // namespace auvsim
