#pragma once
// The MPC controller (controller.kind "mpc"): one Ipopt problem over the prediction model named
// by controller.mpc.model, obstacle selection and sound hull inflation, warm starts, fallbacks.
//  tracking_6dof: inputs are body accelerations u'; the plant gets the generalized force from
//                 dynamic inversion tau = M u' - F(nu, eta) with the nominal model (eq. 37),
//                 clamped to actuation.tau_min/max (needs a fully actuated vehicle).
//  horizontal:    inputs [T_prop, delta_r]; the stern planes hold the depth (DepthAutopilot).
//  3d:            inputs [T_prop, delta_r, delta_s].
// A failed solve applies the previous plan shifted by the steps since it was computed (or, with
// no plan, the previous input / zero acceleration), is counted and logged.

#include <memory>

#include "engine/sim/controller.h"

namespace auvsim {

struct World;
struct ResidualGpSlot;

// Throws std::runtime_error when the world cannot be controlled this way (wrong actuation kind,
// wrongly sized weights or bounds).
std::unique_ptr<Controller> MakeMpcController(const World& world);
// GP-MPC: the same controller predicting with nominal + `residual` GP mean (eq. 54, exact
// derivatives through the mean); the GP must follow ResidualLayoutFor(controller.mpc.model).
// It reads the slot's current GP at every solve (online updates replace it between solves).
// With controller.gp.tightening_sigmas > 0 the obstacle constraints are tightened by the GP
// variance propagated along the stored plan (control/gp/plan_uncertainty.h).
// Throws std::runtime_error for a GP of the wrong size.
std::unique_ptr<Controller> MakeMpcController(const World& world,
                                              std::shared_ptr<const ResidualGpSlot> residual);

}  // namespace auvsim
