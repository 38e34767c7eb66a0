#pragma once
// The MPC's obstacle constraints per solve. Prepared once: ellipsoids and cylinders inflated for
// the hull-cover balls plus the safety margin (primitive slots, filled nearest-first by
// ObstacleSelector), mesh obstacles decomposed into inflated pieces (mesh slots, the pieces
// nearest the predicted path). Per solve: every constrained obstacle's position at each stage,
// from its current velocity and, for a resting obstacle whose trigger the plan reaches, its
// motion from that stage on; the growth of GP-MPC's cautious constraints is added per stage.
// Planar prediction models (no z state) get planar constraints inside each inflated depth band.

#include <optional>
#include <vector>

#include "control/mpc/mpc_config.h"
#include "control/mpc/mpc_problem.h"
#include "control/obstacles/inflation.h"
#include "control/obstacles/mesh_constraints.h"
#include "control/obstacles/selection.h"
#include "engine/sim/controller.h"

namespace auvsim {

struct World;

class ObstacleConstraints {
 public:
  explicit ObstacleConstraints(const World& world);
  ObstacleLayout layout() const;
  int slots() const { return primitive_slots_ + mesh_slots_; }

  // Fills par->obstacles (stages 0..horizon) and par->slot_ids, and appends each constrained
  // obstacle to `active`. `plan` holds the predicted vehicle positions at stages 0..horizon,
  // `growth` the per-stage obstacle growth (m); both are read only when slots() > 0.
  void Fill(const ControlRequest& request, const std::vector<Vec3>& plan,
            const std::vector<double>& growth, int horizon, MpcParameters* par,
            std::vector<ActiveConstraint>* active);

 private:
  // A world obstacle as constrained here (inflated once; its centre moves).
  struct Prepared {
    bool usable = false;  // ellipsoid or cylinder (meshes are constrained piecewise)
    bool cylinder = false;
    bool planar = true;         // constraint on x, y only
    Vec3 radii = Vec3::Ones();  // inflated; z = vertical half extent of the inflated shape
    Vec3 static_center = Vec3::Zero();
    Vec3 motion_velocity = Vec3::Zero();
    double trigger_distance = 0.0;
  };

  const World& world_;
  bool planar_model_;
  double period_;
  ObstacleSelector selector_;
  HullCover cover_;
  std::vector<Prepared> obstacles_;
  std::optional<MeshConstraintSet> meshes_;
  int primitive_slots_ = 0;
  int mesh_slots_ = 0;
};

}  // namespace auvsim
