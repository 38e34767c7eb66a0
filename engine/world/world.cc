#include "engine/world/world.h"

#include <exception>
#include <string>

#include "engine/geometry/mesh_loader.h"
#include "engine/world/world_path.h"

namespace auvsim {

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
    try {
      // The resolved world keeps the absolute path so world.resolved.yaml loads from anywhere.
      const std::filesystem::path path = ResolveWorldRelativePath(mesh->file, loaded.file);
      world.meshes[i] = LoadTriangleMesh(path, mesh->scale);
      mesh->file = path.string();
    } catch (const std::exception& e) {
      throw SpecError(loaded.locations.Find(key), key,
                      std::string("expected a readable, non-empty mesh, got ") + e.what());
    }
  }
  return world;
}

}  // namespace auvsim
