#pragma once
// The MPC prediction models (controller.mpc.model) as one table: what each model's state and
// input are, which actuation it needs and what the GP residual corrects. The loader's checks,
// the plots' bound overlays, GP residual sampling and the MPC (control/models/
// prediction_model_registry.h adds the dynamics) all read it; a new model is one row here and
// one entry there.
//   tracking_6dof: x = [u v w p q r x y z phi theta psi], u' = body accelerations (paper eq. 20-37)
//   horizontal:    x = [u v r x y psi], u = [T_prop, delta_r]            (eq. 8-19, 38-42)
//   3d:            x = [u v w q r x y z theta psi], u = [T_prop, delta_r, delta_s]     (§4.4)

#include <array>
#include <string_view>
#include <vector>

namespace auvsim {

enum class PredictionModel { kTracking6Dof, kHorizontal, k3d };

// The names as the world file spells them, in enum order (the archives read and write these).
const std::vector<std::string_view>& EnumNames(PredictionModel);

// The plant's state [nu; eta] by name; a model's state is a selection of these entries.
inline constexpr std::array<std::string_view, 12> kVehicleStateNames = {
    "u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"};

// What a model's input is to the plant.
enum class ModelInputKind {
  kActuatorCommands,   // the leading actuator commands [thrust, rudder(, stern)] themselves
  kBodyAccelerations,  // u', reaching a fully actuated plant through dynamic inversion
};

struct PredictionModelInfo {
  PredictionModel id;
  std::string_view name;
  std::vector<int> vehicle_states;  // index into [nu; eta] of each model-state entry, in order
  std::vector<std::string_view> input_names;
  ModelInputKind input_kind;
  std::string_view actuation;  // the vehicle.actuation.kind it needs
  // The guidance's pitch reference follows the line of sight (else the reference pitch is 0).
  bool follows_line_of_sight_pitch;
  // Model-state indices the GP residual corrects (its outputs); the GP reads these and every
  // model input.
  std::vector<int> residual_velocities;

  int states() const { return static_cast<int>(vehicle_states.size()); }
  int inputs() const { return static_cast<int>(input_names.size()); }
  std::vector<std::string_view> StateNames() const;
  // The model-state index of the named plant state, or -1 when the model does not carry it.
  int StateIndex(std::string_view name) const;
  // Model-state indices of x, y and, when the model has it, z (planar models: x, y only).
  std::vector<int> PositionIndices() const;
  bool planar() const { return StateIndex("z") < 0; }
  // Whether empty controller.mpc.input_min/max default to the actuator limits (else required).
  bool InputBoundsFromActuators() const { return input_kind == ModelInputKind::kActuatorCommands; }
};

const PredictionModelInfo& InfoOf(PredictionModel model);

}  // namespace auvsim
