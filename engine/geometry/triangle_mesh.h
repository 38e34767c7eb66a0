#pragma once
// A triangle mesh in its own frame (scale already applied), shared read-only by the clearance
// checker, the MPC's ellipsoid conversion and the renderer.

#include <array>
#include <string>
#include <vector>

#include "engine/common/types.h"

namespace auvsim {

struct TriangleMesh {
  std::string source;  // file it was loaded from
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

}  // namespace auvsim
