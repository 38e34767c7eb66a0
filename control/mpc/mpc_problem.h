#pragma once
// The data of one MPC optimal-control problem (paper eq. 43-46), independent of the model:
// fixed configuration (weights, bounds, constraint layout) and per-solve parameters (measured
// state, previous input, reference per stage, obstacle constraints per stage).

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "engine/common/types.h"

namespace auvsim {

struct MpcConfig {
  int horizon = 15;
  Eigen::VectorXd Q, R, S;               // diagonal weights
  Eigen::VectorXd state_min, state_max;  // +-inf where unconstrained
  Eigen::VectorXd input_min, input_max;
  int obstacle_slots = 0;            // obstacles constrained per stage
  std::vector<double> ball_offsets;  // hull-cover ball centres along body x from the CB
  double cbf_gamma = 1.0;            // h(k+1) >= (1 - gamma) h(k); 1 = distance constraint
  double slack_penalty = 1e3;        // rho in rho * (s + s^2)
  // The state bounds as soft rows (control/mpc/soft_state_rows.h) instead of variable bounds.
  bool soft_state_bounds = false;
  double state_bound_penalty = 1e4;  // their rho
  // The seabed half-space: the hull's axis ends (offsets along body x from the CB) stay at
  // z <= seabed_max_z (seabed depth - hull radius - safety margin); +inf = no seabed.
  double seabed_max_z = std::numeric_limits<double>::infinity();
  std::vector<double> hull_axis_ends;
};

// One obstacle constraint at one stage, already inflated for the hull ball and the margin:
// sum_i (q_i / radii_i)^2 >= 1 with q = axes^T (p - center), over x, y (planar) or x, y, z.
// `axes` holds the semi-axis directions (NED) as columns; a planar constraint's turn about z only.
struct StageObstacle {
  bool enabled = false;
  bool planar = true;
  Vec3 center = Vec3::Zero();
  Vec3 radii = Vec3::Ones();
  Mat3 axes = Mat3::Identity();
};

struct MpcParameters {
  Eigen::VectorXd x0;                  // measured state (model order)
  Eigen::VectorXd u_prev;              // input applied now (for the first Delta u)
  std::vector<Eigen::VectorXd> x_ref;  // stages 0..p (stage 0 unused by the cost)
  // [stage 0..p][slot]: the constraint at stage k uses the obstacle's predicted pose at t_k.
  std::vector<std::vector<StageObstacle>> obstacles;
  std::vector<int> slot_ids;  // obstacle id per slot (-1 = empty), for warm starts
};

}  // namespace auvsim
