#pragma once
// Open-loop REMUS 100 scenarios of docs/references.md#remus100, run on the plant and on the
// independent reference integrator with identical input schedules, sampled at a common rate.

#include <functional>
#include <vector>

#include "engine/common/types.h"
#include "engine/spec/world_spec.h"
#include "tests/engine/plant/support/reference_remus.h"

namespace auvsim::testing {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Prestero's straight-run equilibrium at 1500 RPM (docs/references.md#remus-steady).
double EquilibriumSpeed(const Remus100Coefficients& c);  // sqrt(Xprop / -Xuu)
double EquilibriumRoll(const Remus100Coefficients& c);   // asin(Kprop / (zg W))

struct Scenario {
  VehicleSpec vehicle;  // instantaneous fins (no rate limits), limits wide enough for the steps
  EnvironmentSpec environment;
  double duration = 60.0;
  std::function<ReferenceInputs(double)> inputs;  // piecewise constant, sampled at step starts
};

// W - B as given, thrust Xprop, starting at the straight-run equilibrium (u, phi).
Scenario MakeScenario(double weight_minus_buoyancy);
Scenario RudderStepScenario();  // +4 deg at 10-40 s, -4 deg at 40-70 s, W = B
Scenario SternStepScenario(double stern_rad, double weight_minus_buoyancy);  // step at t = 2 s

struct Sample {
  double t;
  Vec12 x;  // [nu, position, euler]
};

// Samples every `sample_period` (a multiple of both step sizes), starting with t = 0.
std::vector<Sample> RunPlant(const Scenario& s, double physics_rate, double sample_period);
std::vector<Sample> RunReference(const Scenario& s, double step, double sample_period);

// Mean of state component `index` over samples with from <= t <= to.
double MeanOver(const std::vector<Sample>& samples, int index, double from, double to);
const Sample& SampleAt(const std::vector<Sample>& samples, double t);

}  // namespace auvsim::testing
