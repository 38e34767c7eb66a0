#pragma once
// Semantic checks across fields, run after the strict read: each error is a SpecError at the
// offending key's location (looked up in the SourceMap).

#include "engine/spec/load_world.h"

namespace auvsim {

void ValidateWorld(const WorldSpec& spec, const SourceMap& locations);
// The checks GP residual training (auvsim train-gp) adds for a world of any controller.kind:
// controller.mpc.model fits vehicle.actuation.kind, the excitation spans two control periods.
void ValidateResidualTraining(const WorldSpec& spec, const SourceMap& locations);

}  // namespace auvsim
