#include "render/attitude_indicator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace auvsim {
namespace {

constexpr Color kRimColor{0.85f, 0.9f, 0.95f, 0.9f};
constexpr Color kHorizonColor{0.35f, 0.95f, 1.0f, 1.0f};
constexpr Color kLadderColor{0.85f, 0.9f, 0.95f, 0.7f};
constexpr Color kVehicleColor{0.95f, 0.78f, 0.15f, 1.0f};  // the hull's yellow
constexpr Color kLabelColor{1.0f, 1.0f, 1.0f, 1.0f};
constexpr int kRimSegments = 32;
constexpr double kLadderStep = 10.0 * std::numbers::pi / 180.0;
constexpr int kLadderRungs = 2;           // each side of the horizon: +-10 and +-20 degrees
constexpr double kLadderHalfWidth = 0.3;  // of the radius
constexpr double kPinnedOffset = 0.95;    // of the radius: the furthest the horizon moves
constexpr double kDegrees = 180.0 / std::numbers::pi;

std::string Label(const char* format, double value) {
  char buffer[48];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

}  // namespace

AttitudeIndicator MakeAttitudeIndicator(const Vec3& euler, const Eigen::Vector2d& centre,
                                        double radius) {
  const double roll = euler.x(), pitch = euler.y(), yaw = euler.z();
  AttitudeIndicator out;

  OverlayLine rim{{}, kRimColor};
  for (int k = 0; k <= kRimSegments; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kRimSegments;
    rim.points.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  out.lines.push_back(std::move(rim));

  // Rolling to starboard turns the seen horizon anticlockwise (its right end rises, y is down);
  // pitching up moves it down the screen, along `down`.
  const Eigen::Vector2d along(std::cos(roll), -std::sin(roll));
  const Eigen::Vector2d down(std::sin(roll), std::cos(roll));
  const double pixels_per_rad = radius / kAttitudeFullScalePitch;
  const double limit = kPinnedOffset * radius;
  const auto chord = [&](double offset, double half_width, Color color) {
    const Eigen::Vector2d mid = centre + offset * down;
    const Eigen::Vector2d half = half_width * along;
    return OverlayLine{{mid - half, mid + half}, color};
  };
  const double horizon = std::clamp(pixels_per_rad * pitch, -limit, limit);
  out.lines.push_back(
      chord(horizon, std::sqrt(radius * radius - horizon * horizon), kHorizonColor));
  for (int rung = -kLadderRungs; rung <= kLadderRungs; ++rung) {
    if (rung == 0) continue;
    const double offset = pixels_per_rad * (pitch - rung * kLadderStep);
    if (std::abs(offset) < limit) {
      out.lines.push_back(chord(offset, kLadderHalfWidth * radius, kLadderColor));
    }
  }

  // Fixed vehicle symbol: wings and a wedge pointing at the centre.
  const auto at = [&](double x, double y) -> Eigen::Vector2d {
    return centre + radius * Eigen::Vector2d(x, y);
  };
  out.lines.push_back(OverlayLine{{at(-0.6, 0), at(-0.22, 0), at(0, 0.18), at(0.22, 0), at(0.6, 0)},
                                  kVehicleColor});

  const int x = static_cast<int>(std::lround(centre.x() + radius + 6.0));
  const int y = static_cast<int>(std::lround(centre.y() - 15.0));
  const double heading = std::fmod(yaw * kDegrees + 360.0, 360.0);
  out.labels.push_back({Label("heading %5.1f", heading), x, y, kLabelColor});
  out.labels.push_back({Label("pitch  %+5.1f", pitch * kDegrees), x, y + 11, kLabelColor});
  out.labels.push_back({Label("roll   %+5.1f", roll * kDegrees), x, y + 22, kLabelColor});
  return out;
}

}  // namespace auvsim
