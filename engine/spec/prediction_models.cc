#include "engine/spec/prediction_models.h"

#include <stdexcept>
#include <string>

namespace auvsim {
namespace {

// One row per model, in enum order.
const std::vector<PredictionModelInfo>& Table() {
  static const std::vector<PredictionModelInfo> table = {
      {PredictionModel::kTracking6Dof,
       "tracking_6dof",
       {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11},
       {"udot", "vdot", "wdot", "pdot", "qdot", "rdot"},
       ModelInputKind::kBodyAccelerations,
       "fully_actuated",
       false,
       {0, 1, 2, 3, 4, 5}},
      {PredictionModel::kHorizontal,
       "horizontal",
       {0, 1, 5, 6, 7, 11},
       {"thrust", "rudder"},
       ModelInputKind::kActuatorCommands,
       "underactuated",
       false,
       {0, 1, 2}},
      {PredictionModel::k3d,
       "3d",
       {0, 1, 2, 4, 5, 6, 7, 8, 10, 11},
       {"thrust", "rudder", "stern"},
       ModelInputKind::kActuatorCommands,
       "underactuated",
       true,
       {0, 1, 2, 3, 4}},
  };
  return table;
}

}  // namespace

const std::vector<std::string_view>& EnumNames(PredictionModel) {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const PredictionModelInfo& info : Table()) out.push_back(info.name);
    return out;
  }();
  return names;
}

const PredictionModelInfo& InfoOf(PredictionModel model) {
  const auto i = static_cast<size_t>(model);
  if (i >= Table().size() || Table()[i].id != model) {
    // Appended piecewise: `"literal" + std::string` trips a GCC 12 -Wrestrict false positive.
    std::string what = "prediction-model table: no row for model ";
    what += std::to_string(i);
    throw std::logic_error(what);
  }
  return Table()[i];
}

std::vector<std::string_view> PredictionModelInfo::StateNames() const {
  std::vector<std::string_view> names;
  for (int entry : vehicle_states) names.push_back(kVehicleStateNames[entry]);
  return names;
}

int PredictionModelInfo::StateIndex(std::string_view state) const {
  for (int i = 0; i < states(); ++i) {
    if (kVehicleStateNames[vehicle_states[i]] == state) return i;
  }
  return -1;
}

std::vector<int> PredictionModelInfo::PositionIndices() const {
  std::vector<int> indices;
  for (std::string_view axis : {"x", "y", "z"}) {
    if (const int i = StateIndex(axis); i >= 0) indices.push_back(i);
  }
  return indices;
}

}  // namespace auvsim
