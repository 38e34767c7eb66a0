#pragma once
// The MPC controller (controller.kind "mpc"): one Ipopt problem over the prediction model named
// by controller.mpc.model, composed of MpcConfigFromSpec (the fixed problem), Guidance (the
// reference along the horizon), ObstacleConstraints (the per-stage obstacle constraints),
// MpcSolver (Ipopt with warm starts) and ModelCommand (model input -> plant command: dynamic
// inversion for tracking_6dof, a depth autopilot's stern plane for horizontal).
// A failed solve applies the previous plan shifted by the steps since it was computed (or, with
// no plan, the previous input / zero acceleration), is counted and logged.

#include <functional>
#include <memory>
#include <vector>

#include "control/mpc/mpc_nlp.h"
#include "control/mpc/mpc_problem.h"
#include "engine/sim/controller.h"

namespace auvsim {

struct World;

// What an extension of the MPC (GP-MPC, control/gp_mpc) replaces: the NLP it solves, and the
// growth of the obstacles along the horizon.
struct MpcExtension {
  // The NLP over the extended prediction model (the nominal model's when empty).
  std::function<MpcNlpBase*(const MpcConfig&)> make_nlp;
  // Obstacle growth (m) at stages 0..horizon from the stored plan, whose stage 0 is
  // `steps_since_solution` steps old; empty: no growth. Called only while a plan is stored.
  std::function<std::vector<double>(const MpcNlpBase& nlp, int steps_since_solution)>
      obstacle_growth;
};

// The world was validated by the loader: sizes and actuation fit the prediction model.
std::unique_ptr<Controller> MakeMpcController(const World& world, MpcExtension extension = {});

}  // namespace auvsim
