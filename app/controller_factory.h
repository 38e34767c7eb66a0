#pragma once
// The built-in controllers by controller.kind: the wiring between the world file and control/.

#include <memory>

#include "engine/sim/controller.h"
#include "engine/world/world.h"

namespace auvsim {

// Builds the controller the world asks for (controller.kind). Throws std::runtime_error with a
// clear message when it cannot (e.g. a GP model file that does not load).
std::unique_ptr<Controller> MakeController(const World& world);

}  // namespace auvsim
