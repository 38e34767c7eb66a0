#pragma once
// Procedural REMUS 100 geometry: the Myring hull of revolution (Prestero 2001, Table 2.1) and
// the four control fins, as low-poly triangle meshes in the body frame (origin at the centre of
// buoyancy, x forward, y starboard, z down). Used by the renderer and the asset generator.

#include <Eigen/Geometry>

#include "engine/geometry/triangle_mesh.h"

namespace auvsim {

// Myring profile parameters (m, rad); offsets truncate the nose and tail of the ideal shape.
struct MyringProfile {
  double a = 0.191;          // nose length of the ideal profile
  double a_offset = 0.0165;  // missing nose tip
  double b = 0.654;          // midbody length
  double c = 0.541;          // tail length of the ideal profile
  double c_offset = 0.0368;  // missing tail end (propeller hub)
  double n = 2.0;            // nose shape exponent
  double theta = 0.436;      // tail half-angle
  double d = 0.191;          // maximum diameter

  double NoseLength() const { return a - a_offset; }
  double TailLength() const { return c - c_offset; }
  double Length() const { return NoseLength() + b + TailLength(); }  // 1.3327 m for REMUS 100
  // Hull radius at `x_from_nose` in [0, Length()]; 0 outside.
  double Radius(double x_from_nose) const;
};

struct FinGeometry {
  double x_post = -0.638;  // fin post, m along body x from the CB (Prestero Table 2.2)
  double area = 0.00665;   // planform area of one fin, m^2
  // Span from the effective aspect ratio 2.21 of a hull-mounted fin, AR_e = 2 span^2 / area.
  double span = 0.0857;
  double thickness = 0.008;
  double Chord() const { return area / span; }
};

struct Remus100Geometry {
  MyringProfile profile;
  double cb_from_nose = 0.611;  // Prestero Table A.3
  FinGeometry fin;
};

enum class FinPlacement { kUpperRudder, kLowerRudder, kPortStern, kStarboardStern };
inline constexpr FinPlacement kAllFins[] = {FinPlacement::kUpperRudder, FinPlacement::kLowerRudder,
                                            FinPlacement::kPortStern,
                                            FinPlacement::kStarboardStern};

struct HullMeshOptions {
  int profile_segments = 28;  // rings along the body axis
  int radial_segments = 18;   // vertices around each ring
};

// The hull of revolution in the body frame, closed at both truncated ends. Outward winding.
TriangleMesh MakeMyringHullMesh(const Remus100Geometry& geometry = {},
                                const HullMeshOptions& options = {});

// One fin plate in its own frame: root at z = 0, tip at z = span, post on the z axis, leading
// edge at x = +chord/4, trailing edge at x = -3 chord/4, thickness along y.
TriangleMesh MakeFinMesh(const FinGeometry& fin = {});

// Body-frame pose of a fin plate deflected by `deflection` (rad), sign convention of Prestero:
// +rudder moves the rudder trailing edges to port, +stern moves the stern-plane trailing edges
// down.
Eigen::Isometry3d FinPose(const Remus100Geometry& geometry, FinPlacement placement,
                          double deflection);

// Hull plus the four fins at the given deflections, merged into one mesh.
TriangleMesh MakeRemus100Mesh(double rudder = 0.0, double stern = 0.0,
                              const Remus100Geometry& geometry = {},
                              const HullMeshOptions& options = {});

}  // namespace auvsim
