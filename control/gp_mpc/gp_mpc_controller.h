#pragma once
// The GP-MPC controller (controller.kind "gp_mpc", paper §3.4): the MPC of controller.mpc with a
// learned residual added to its nominal prediction model (eq. 54, mean only). The residual GP is
// loaded from controller.gp.model (written by `auvsim train-gp`) or, when that is empty, trained
// in-run by exciting the plant (TrainResidualModel with controller.gp's sizes).

#include <memory>
#include <string>

#include "control/gp/gp_model.h"
#include "engine/sim/controller.h"
#include "engine/spec/prediction_models.h"

namespace auvsim {

struct World;
struct ResidualGpSlot;

struct ResidualGp {
  std::shared_ptr<const GpModel> model;
  bool loaded = false;  // from controller.gp.model, else trained in-run
  double fit_ms = 0.0;  // wall time to train (0 when loaded)
};

// Throws std::runtime_error when `gp` does not take the inputs / give the outputs that
// controller.mpc.model's residual layout needs; `source` names the model in the message.
void CheckResidualLayout(const GpModel& gp, PredictionModel mpc_model, const std::string& source);

// Loads (path relative to the world file's folder first, then the current directory) or trains
// the world's residual GP. Throws GpError / std::runtime_error with a clear message.
ResidualGp ObtainResidualGp(const World& world);

// The MPC predicting with nominal + `residual` GP mean (eq. 54, exact derivatives through the
// mean); the GP must follow ResidualLayoutFor(controller.mpc.model). It reads the slot's current
// GP at every solve (online updates replace it between solves). With
// controller.gp.tightening_sigmas > 0 the obstacle constraints are grown by the GP variance
// propagated along the stored plan (plan_uncertainty.h).
std::unique_ptr<Controller> MakeResidualMpcController(
    const World& world, std::shared_ptr<const ResidualGpSlot> residual);

// Adds "gp" metrics (training_points, inducing_points, hyperparameters.<output>.sf/.sn/
// .l.<input>, fit_ms, predict_us, loaded) to what the MPC reports.
std::unique_ptr<Controller> MakeGpMpcController(const World& world);

}  // namespace auvsim
