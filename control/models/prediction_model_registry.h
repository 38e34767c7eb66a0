#pragma once
// The dynamics side of the prediction-model table (engine/spec/prediction_models.h), one entry
// per model: its state from a measured vehicle state, its nominal discrete-time step with the
// controller's coefficients, and the plant command a model input stands for. The MPC and GP
// residual sampling take every model-specific step from here.

#include <optional>
#include <stdexcept>

#include <Eigen/Core>

#include "control/depth_autopilot.h"
#include "control/models/horizontal_model.h"
#include "control/models/model_coefficients.h"
#include "control/models/three_d_model.h"
#include "control/models/tracking_inversion.h"
#include "control/models/tracking_model.h"
#include "engine/common/types.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

struct World;

// The measured state in the model's coordinates (the table's state order; yaw as measured).
Eigen::VectorXd ModelStateOf(PredictionModel model, const VehicleState& s);

// Calls `f(nominal)` with the world's prediction model (controller.mpc.model) as its concrete
// type, built with the controller's density-scaled coefficients and period; returns f's result.
template <class F>
decltype(auto) WithNominalModel(const WorldSpec& spec, F&& f) {
  const Remus100Coefficients coeffs =
      DensityScaled(NominalCoefficients(spec), spec.environment.water_density);
  const double period = spec.controller.period;
  switch (spec.controller.mpc.model) {
    case PredictionModel::kTracking6Dof:
      return f(TrackingModel(period));
    case PredictionModel::kHorizontal:
      return f(HorizontalModel(coeffs, period));
    case PredictionModel::k3d:
      return f(ThreeDModel(coeffs, period));
  }
  throw std::logic_error("WithNominalModel: a prediction model without a registry entry");
}

// The plant command for a model input: tracking_6dof inverts the nominal model
// (TrackingInversion), horizontal adds the stern plane of a DepthAutopilot holding the goal's
// depth (else the initial depth), 3d applies the input as it is.
class ModelCommand {
 public:
  explicit ModelCommand(const World& world);
  Eigen::VectorXd Command(const Eigen::VectorXd& input, const VehicleState& s) const;

 private:
  PredictionModel model_;
  std::optional<TrackingInversion> inversion_;
  std::optional<DepthAutopilot> autopilot_;
};

}  // namespace auvsim
