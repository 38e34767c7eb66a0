#include "app/controller_factory.h"

#include <stdexcept>

#include "control/gp_mpc/gp_mpc_controller.h"
#include "control/mpc/mpc_controller.h"
#include "control/open_loop_controller.h"

namespace auvsim {

std::unique_ptr<Controller> MakeController(const World& world) {
  const ControllerSpec& spec = world.spec.controller;
  if (spec.kind == "open_loop") {
    return std::make_unique<OpenLoopController>(spec.schedule, world.NumInputs());
  }
  if (spec.kind == "mpc") return MakeMpcController(world);
  if (spec.kind == "gp_mpc") return MakeGpMpcController(world);
  throw std::runtime_error("controller.kind '" + spec.kind + "' is not available in this build");
}

}  // namespace auvsim
