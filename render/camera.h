#pragma once
// Camera placement (no GL): chase, top (orthographic, fitted to the whole run), orbit, fixed.
// Everything is in NED; the GL drawer turns a CameraView into matrices.

#include <string>

#include "render/scene.h"

namespace auvsim {

struct CameraSettings {
  std::string mode = "chase";        // chase | top | orbit | fixed
  Vec3 position = Vec3(-10, 0, -5);  // fixed: NED eye
  Vec3 target = Vec3::Zero();        // fixed: NED look-at point
};

struct CameraView {
  Vec3 eye = Vec3::Zero();
  Vec3 target = Vec3::UnitX();
  Vec3 up = -Vec3::UnitZ();  // NED "up" is -z
  bool orthographic = false;
  double fov_y = 0.87;            // rad, perspective
  double ortho_half_height = 10;  // m, orthographic
  double near_plane = 0.05, far_plane = 500.0;
};

// Throws std::invalid_argument on an unknown mode.
void CheckCameraMode(const std::string& mode);

// `aspect` = width / height of the frame.
CameraView MakeCameraView(const CameraSettings& settings, const Scene& scene, double aspect);

}  // namespace auvsim
