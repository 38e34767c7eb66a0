#pragma once
// The abstract scene at one instant (MuJoCo's mjv/mjr split): what to draw, in NED world
// coordinates, with no GL dependency. Built from the compiled world and the run's record.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "engine/geometry/myring_hull.h"
#include "engine/geometry/triangle_mesh.h"
#include "engine/record/run_record.h"
#include "engine/world/world.h"

namespace auvsim {

struct Color {
  float r = 1, g = 1, b = 1, a = 1;
};

enum class Material {
  kLit,     // opaque Lambert
  kSeabed,  // opaque Lambert with a world-space grid (motion cue)
  kShell,   // translucent, two-sided, drawn after everything opaque
};

struct SceneMesh {
  std::shared_ptr<const TriangleMesh> mesh;
  Eigen::Affine3d pose = Eigen::Affine3d::Identity();  // mesh frame -> NED (may scale)
  Color color;
  Material material = Material::kLit;
};

struct ScenePolyline {
  std::vector<Vec3> points;  // NED
  Color color;
  float width_px = 2.0f;
};

struct OverlayText {
  std::string text;
  // Top-left corner in font units (one stb_easy_font pixel; the drawer scales them by
  // max(1, frame height / 240)).
  int x = 0, y = 0;
  Color color;
};

// A polyline in the overlay, in the font units of OverlayText (origin top-left, y down).
struct OverlayLine {
  std::vector<Eigen::Vector2d> points;
  Color color;
};

struct Scene {
  double time = 0.0;
  VehicleState vehicle;
  // The heading a chase view follows: the vehicle's yaw low-pass filtered over the recorded
  // past only, so yaw jitter does not shake the picture and a live frame (sim.render()) equals
  // the re-rendered one.
  double view_heading = 0.0;
  Eigen::AlignedBox3d bounds;  // extent of the whole run (path, obstacles, goal), NED
  std::vector<SceneMesh> meshes;
  std::vector<ScenePolyline> lines;
  std::vector<OverlayText> overlay;
  std::vector<OverlayLine> overlay_lines;  // drawn under the text
};

struct SceneOptions {
  bool overlay = true;
  bool trail = true;
  bool plan = true;
  bool constraint_shells = true;
};

// Unit primitives shared by every scene (low-poly: llvmpipe is vertex-bound).
struct PrimitiveMeshes {
  std::shared_ptr<const TriangleMesh> sphere;    // radius 1
  std::shared_ptr<const TriangleMesh> cylinder;  // radius 1, z in [-0.5, 0.5], capped
  std::shared_ptr<const TriangleMesh> quad;      // [-0.5, 0.5]^2 at z = 0, facing -z (up)
  std::shared_ptr<const TriangleMesh> hull;      // REMUS 100 hull, body frame
  std::shared_ptr<const TriangleMesh> fin;       // one fin plate, fin frame
  std::shared_ptr<const TriangleMesh> blade;     // one propeller blade (a fin plate), fin frame
  static PrimitiveMeshes Make();
};

class SceneBuilder {
 public:
  // Both must outlive the builder.
  SceneBuilder(const World& world, const RunRecord& record, SceneOptions options = {});

  Scene Build(double time) const;
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  const PrimitiveMeshes& primitives() const { return primitives_; }

 private:
  void AddVehicle(const VehicleState& state, const Eigen::VectorXd& inputs, Scene* scene) const;
  void AddObstacles(double time, Scene* scene) const;
  void AddConstraintShells(double time, Scene* scene) const;
  void AddMissionMarkers(double time, Scene* scene) const;
  void AddOverlay(double time, const VehicleState& state, Scene* scene) const;
  double ViewHeading(double time) const;

  const World& world_;
  const RunRecord& record_;
  SceneOptions options_;
  PrimitiveMeshes primitives_;
  Remus100Geometry geometry_;
  Eigen::AlignedBox3d bounds_;
  std::vector<Vec3> reference_path_;
};

}  // namespace auvsim
