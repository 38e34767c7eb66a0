#pragma once
// Loading obstacle meshes with assimp (OBJ, STL, PLY, glTF, ... anything it reads): every mesh of
// the scene merged into one TriangleMesh, triangulated, identical vertices joined, node
// transforms applied and `scale` multiplied in per axis. The obstacle pose (position, zyx
// orientation) is applied by the users of the mesh, not baked in.

#include <filesystem>
#include <memory>

#include "engine/common/types.h"
#include "engine/geometry/triangle_mesh.h"

namespace auvsim {

// Throws std::runtime_error naming `path` and what is wrong when the file is missing,
// unreadable, has no triangles, or only zero-area triangles.
std::shared_ptr<const TriangleMesh> LoadTriangleMesh(const std::filesystem::path& path,
                                                     const Vec3& scale);

}  // namespace auvsim
