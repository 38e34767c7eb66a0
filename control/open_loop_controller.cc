#include "control/open_loop_controller.h"

namespace auvsim {

OpenLoopController::OpenLoopController(std::vector<ScheduleStep> schedule, int num_inputs)
    : schedule_(std::move(schedule)), num_inputs_(num_inputs) {}

ControlResult OpenLoopController::Compute(const ControlRequest& request) {
  ControlResult result;
  result.command = Eigen::VectorXd::Zero(num_inputs_);
  for (const ScheduleStep& step : schedule_) {
    if (step.t > request.t) break;
    result.command = step.inputs;
  }
  return result;
}

}  // namespace auvsim
