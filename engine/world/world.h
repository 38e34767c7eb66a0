#pragma once
// The compiled world: the validated spec plus everything derived from it once (reference
// functions, loaded meshes, resolved paths). Immutable during a run; the run's mutable state
// (plant, obstacle motion, recorders) lives elsewhere.

#include <filesystem>
#include <memory>
#include <vector>

#include "engine/geometry/triangle_mesh.h"
#include "engine/spec/load_world.h"
#include "engine/spec/world_spec.h"
#include "engine/world/reference.h"

namespace auvsim {

struct World {
  WorldSpec spec;
  std::filesystem::path file;  // the world file it was loaded from (may be empty in tests)
  Reference reference;
  // One entry per spec.obstacles element; non-null for mesh obstacles only.
  std::vector<std::shared_ptr<const TriangleMesh>> meshes;

  int NumInputs() const { return spec.vehicle.actuation.kind == "fully_actuated" ? 6 : 3; }
};

// Derives the compiled world from a validated spec. Loads meshes (paths relative to the world
// file's folder first, then the current directory). Throws SpecError on a mesh that fails.
World CompileWorld(const LoadedWorld& loaded);

}  // namespace auvsim
