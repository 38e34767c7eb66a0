#pragma once
// Checks a finished run against the world's `expect:` block.

#include <vector>

#include "engine/record/metrics.h"
#include "engine/record/trajectory_table.h"
#include "engine/spec/world_spec.h"

namespace auvsim {

std::vector<ExpectationResult> EvaluateExpectations(const ExpectSpec& expect,
                                                    const RunMetrics& metrics,
                                                    const TrajectoryTable& trajectory);

}  // namespace auvsim
