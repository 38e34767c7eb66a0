#pragma once
// Signed clearance between the vehicle hull (a capsule) and every obstacle of the world plus the
// seabed plane: the query. When to ask it during a run is engine/sim/clearance_scheduler.h.
//
// Definition (same for every obstacle kind): with S the hull's axis segment and r its radius,
//   clearance = min over s in S of sd_O(s) - r,
// where sd_O is the obstacle's signed distance function (negative inside). When apart this is
// the exact Euclidean hull-to-obstacle distance; it is <= 0 exactly when they touch or overlap,
// and then its magnitude is the deepest intrusion of the hull's axis-swept ball.
//
// Methods: ellipsoids, vertical elliptic cylinders and the seabed are computed analytically
// (closed-form or monotone 1-D root finding for the point distance, exact convex 1-D minimisation
// along the axis, since sd of a convex set is convex). Meshes use FCL (capsule vs
// BVHModel<OBBRSS>, exact triangle distances) for the distance, and the angle-weighted
// pseudo-normal at the nearest feature for inside/outside on closed, consistently oriented
// meshes; open meshes are treated as surfaces (no inside). A bounding-sphere broad phase visits
// obstacles nearest first and stops once no remaining one can beat the best clearance.

#include <memory>
#include <vector>

#include "engine/common/types.h"
#include "engine/world/obstacle_state.h"
#include "engine/world/world.h"

namespace auvsim {

struct ClearanceSample {
  static constexpr int kSeabed = -1;   // `obstacle` when the seabed is nearest
  static constexpr int kNothing = -2;  // no obstacle and no seabed: clearance is +infinity

  double time = 0.0;
  double clearance = kInf;             // m, signed (negative = penetration)
  int obstacle = kNothing;             // index into WorldSpec::obstacles, or kSeabed / kNothing
  Vec3 hull_point = Vec3::Zero();      // NED point on the hull surface nearest the obstacle
  Vec3 obstacle_point = Vec3::Zero();  // NED point on the obstacle surface nearest the hull
};

class HullClearance {
 public:
  explicit HullClearance(const World& world);
  ~HullClearance();
  HullClearance(HullClearance&&) noexcept;
  HullClearance& operator=(HullClearance&&) noexcept;

  // Minimum signed clearance over all obstacles (poses from `obstacles`, matched by id) and the
  // seabed. `time` is copied into the sample. Broad phase: obstacles are visited by increasing
  // lower bound from an enclosing shape whose distance to the hull axis is closed-form (the
  // infinite vertical circular cylinder of an elliptic cylinder's larger radius, the sphere of
  // an ellipsoid's largest semi-axis, a mesh's bounding sphere), the rest skipped once a bound
  // reaches the best exact value.
  ClearanceSample Measure(const VehicleState& s, const ObstacleStates& obstacles,
                          double time = 0.0) const;

  // A lower bound on Measure's clearance that equals it whenever it is below `needed` (with
  // `needed` = inf, Measure's clearance itself): the same broad phase, stopped also once a bound
  // reaches `needed`. For a check "clearance >= needed" and a conservative step by the clearance
  // (a planner's).
  double BoundedClearance(const VehicleState& s, const ObstacleStates& obstacles,
                          double needed) const;

  // Clearance to one obstacle only (no broad phase); used by tests and diagnostics.
  ClearanceSample MeasureObstacle(const VehicleState& s, const ObstacleState& obstacle) const;
  ClearanceSample MeasureSeabed(const VehicleState& s) const;

  // Farthest hull point from the CB (|center_offset| + length/2): the lever arm of rotation.
  double HullReach() const;
  // Farthest point of the hull's axis segment from the CB (|center_offset| + length/2 - radius):
  // the clearance moves no more than the axis does.
  double AxisReach() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace auvsim
