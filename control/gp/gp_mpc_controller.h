#pragma once
// The GP-MPC controller (controller.kind "gp_mpc", paper §3.4): the MPC of controller.mpc with a
// learned residual added to its nominal prediction model (eq. 54, mean only). The residual GP is
// loaded from controller.gp.model (written by `auvsim train-gp`) or, when that is empty, trained
// in-run by exciting the plant (TrainResidualModel with controller.gp's sizes).

#include <memory>
#include <string>

#include "engine/sim/controller.h"
#include "control/gp/gp_model.h"

namespace auvsim {

struct World;

struct ResidualGp {
  std::shared_ptr<const GpModel> model;
  bool loaded = false;  // from controller.gp.model, else trained in-run
  double fit_ms = 0.0;  // wall time to train (0 when loaded)
};

// Throws std::runtime_error when `gp` does not take the inputs / give the outputs that
// controller.mpc.model's residual layout needs; `source` names the model in the message.
void CheckResidualLayout(const GpModel& gp, const std::string& mpc_model,
                         const std::string& source);

// Loads (path relative to the world file's folder first, then the current directory) or trains
// the world's residual GP. Throws GpError / std::runtime_error with a clear message.
ResidualGp ObtainResidualGp(const World& world);

// Adds "gp" metrics (training_points, inducing_points, hyperparameters.<output>.sf/.sn/
// .l.<input>, fit_ms, predict_us, loaded) to what the MPC reports.
std::unique_ptr<Controller> MakeGpMpcController(const World& world);

}  // namespace auvsim
