#pragma once
// controller.kind: open_loop — a scripted schedule of actuator inputs: each step's inputs apply
// from its time until the next step's.

#include <vector>

#include "engine/sim/controller.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

class OpenLoopController : public Controller {
 public:
  OpenLoopController(std::vector<ScheduleStep> schedule, int num_inputs);
  ControlResult Compute(const ControlRequest& request) override;

 private:
  std::vector<ScheduleStep> schedule_;
  int num_inputs_;
};

}  // namespace auvsim
