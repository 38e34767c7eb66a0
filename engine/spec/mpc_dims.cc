#include "engine/spec/load_world.h"

namespace auvsim {

MpcModelDims MpcDims(std::string_view model) {
  if (model == "tracking_6dof") return {12, 6};
  if (model == "horizontal") return {6, 2};
  if (model == "3d") return {10, 3};
  return {};
}

}  // namespace auvsim
