#include "control/models/prediction_model_registry.h"

#include "engine/world/world.h"

namespace auvsim {

Eigen::VectorXd ModelStateOf(PredictionModel model, const VehicleState& s) {
  const std::vector<int>& entries = InfoOf(model).vehicle_states;
  const Vec12 full = ToVec12(s);
  Eigen::VectorXd x(static_cast<Eigen::Index>(entries.size()));
  for (size_t i = 0; i < entries.size(); ++i) x[static_cast<Eigen::Index>(i)] = full[entries[i]];
  return x;
}

ModelCommand::ModelCommand(const World& world) : model_(world.spec.controller.mpc.model) {
  const VehicleSpec& vehicle = world.spec.vehicle;
  switch (model_) {
    case PredictionModel::kTracking6Dof:
      inversion_.emplace(world.spec);
      break;
    case PredictionModel::kHorizontal: {
      const double depth =
          world.spec.mission.goal ? world.spec.mission.goal->position.z() : vehicle.initial.z;
      autopilot_.emplace(depth, vehicle.actuation.stern.min, vehicle.actuation.stern.max);
      break;
    }
    case PredictionModel::k3d:
      break;
  }
}

Eigen::VectorXd ModelCommand::Command(const Eigen::VectorXd& input, const VehicleState& s) const {
  Eigen::VectorXd cmd;
  switch (model_) {
    case PredictionModel::kTracking6Dof:
      cmd = inversion_->Command(input.head<6>(), s);
      break;
    case PredictionModel::kHorizontal:
      cmd.resize(3);
      cmd << input[0], input[1], autopilot_->SternPlane(s);
      break;
    case PredictionModel::k3d:
      cmd = input;
      break;
  }
  return cmd;
}

}  // namespace auvsim
