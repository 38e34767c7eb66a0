#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace auvsim {
namespace {

// Chase: behind and above the CB along the filtered heading, looking at a point ahead at the
// vehicle's depth, so the vehicle sits below the centre and what lies ahead fills the frame.
constexpr double kChaseDistance = 3.6;   // m behind the CB
constexpr double kChaseHeight = 1.0;     // m above
constexpr double kChaseLookAhead = 6.0;  // m ahead of the CB
constexpr double kOrbitRadius = 7.0;     // m around the vehicle
constexpr double kOrbitHeight = 2.5;
constexpr double kOrbitPeriod = 40.0;  // s per revolution
constexpr double kTopMargin = 1.1;     // fraction of the fitted extent

double FarPlane(const Scene& scene) {
  return std::max(500.0, 4.0 * scene.bounds.diagonal().norm());
}

}  // namespace

void CheckCameraMode(const std::string& mode) {
  if (mode != "chase" && mode != "top" && mode != "orbit" && mode != "fixed") {
    throw std::invalid_argument("unknown camera '" + mode +
                                "' (expected chase, top, orbit or fixed)");
  }
}

CameraView MakeCameraView(const CameraSettings& settings, const Scene& scene, double aspect) {
  CheckCameraMode(settings.mode);
  CameraView view;
  view.far_plane = FarPlane(scene);
  const Vec3 vehicle = scene.vehicle.position;
  if (settings.mode == "chase") {
    // Heading only, and filtered: pitch and roll would make the camera sway with every wave of
    // the plan, and they read against the level seabed and horizon this way.
    const double psi = scene.view_heading;
    const Vec3 heading(std::cos(psi), std::sin(psi), 0.0);
    view.eye = vehicle - kChaseDistance * heading - Vec3(0, 0, kChaseHeight);
    view.target = vehicle + kChaseLookAhead * heading;
  } else if (settings.mode == "orbit") {
    const double angle = 2.0 * std::numbers::pi * scene.time / kOrbitPeriod;
    view.eye = vehicle + kOrbitRadius * Vec3(std::cos(angle), std::sin(angle), 0.0) -
               Vec3(0, 0, kOrbitHeight);
    view.target = vehicle;
  } else if (settings.mode == "fixed") {
    view.eye = settings.position;
    view.target = settings.target;
    if ((view.eye - view.target).norm() < 1e-9) {
      throw std::invalid_argument("fixed camera: camera_position equals camera_target");
    }
  } else {  // top: north up, east right, like a chart
    Eigen::AlignedBox3d box = scene.bounds;
    box.extend(vehicle);
    const Vec3 center = box.center();
    const Vec3 size = box.sizes();
    view.orthographic = true;
    view.ortho_half_height = kTopMargin * std::max({0.5 * size.x(), 0.5 * size.y() / aspect, 1.0});
    const double above = 0.5 * size.z() + 50.0;
    view.eye = Vec3(center.x(), center.y(), center.z() - above);
    view.target = Vec3(center.x(), center.y(), center.z());
    view.up = Vec3::UnitX();
    view.near_plane = 0.1;
    view.far_plane = 2.0 * above + 1000.0;
  }
  // Looking straight along "up" has no defined roll; tilt the up vector then.
  const Vec3 forward = (view.target - view.eye).normalized();
  if (std::abs(forward.dot(view.up)) > 0.999) view.up = Vec3::UnitX();
  return view;
}

}  // namespace auvsim
