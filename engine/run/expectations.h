#pragma once
// Checks a finished run against the world's `expect:` block.

#include <vector>

#include "engine/run/metrics.h"
#include "engine/run/trajectory_recorder.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

std::vector<ExpectationResult> EvaluateExpectations(const ExpectSpec& expect,
                                                    const RunMetrics& metrics,
                                                    const TrajectoryRecorder& trajectory);

}  // namespace auvsim
