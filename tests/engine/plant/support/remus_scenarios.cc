#include "tests/engine/plant/support/remus_scenarios.h"

#include <cmath>
#include <stdexcept>

#include "engine/plant/plant.h"

namespace auvsim::testing {

double EquilibriumSpeed(const Remus100Coefficients& c) { return std::sqrt(c.Xprop / -c.Xuu); }
double EquilibriumRoll(const Remus100Coefficients& c) { return std::asin(c.Kprop / (c.zg * c.W)); }

Scenario MakeScenario(double weight_minus_buoyancy) {
  Scenario s;
  Remus100Coefficients& c = s.vehicle.coefficients;
  c.B = c.W - weight_minus_buoyancy;
  s.vehicle.actuation.rudder = {-0.5, 0.5, 0.0};
  s.vehicle.actuation.stern = {-0.5, 0.5, 0.0};
  s.vehicle.initial.u = EquilibriumSpeed(c);
  s.vehicle.initial.phi = EquilibriumRoll(c);
  const double thrust = c.Xprop;
  s.inputs = [thrust](double) {
    ReferenceInputs in;
    in.thrust = thrust;
    return in;
  };
  return s;
}

Scenario RudderStepScenario() {
  Scenario s = MakeScenario(0.0);
  s.duration = 70.0;
  const double thrust = s.vehicle.coefficients.Xprop;
  s.inputs = [thrust](double t) {
    ReferenceInputs in;
    in.thrust = thrust;
    if (t >= 10.0 && t < 40.0) in.rudder = 4.0 * kDeg;
    if (t >= 40.0 && t < 70.0) in.rudder = -4.0 * kDeg;
    return in;
  };
  return s;
}

Scenario SternStepScenario(double stern_rad, double weight_minus_buoyancy) {
  Scenario s = MakeScenario(weight_minus_buoyancy);
  const double thrust = s.vehicle.coefficients.Xprop;
  s.inputs = [thrust, stern_rad](double t) {
    ReferenceInputs in;
    in.thrust = thrust;
    if (t >= 2.0) in.stern = stern_rad;
    return in;
  };
  return s;
}

namespace {
long StepsPer(double period, double step) {
  const long n = std::lround(period / step);
  if (n < 1 || std::abs(n * step - period) > 1e-9 * period) {
    throw std::invalid_argument("sample period must be a multiple of the step");
  }
  return n;
}
}  // namespace

std::vector<Sample> RunPlant(const Scenario& s, double physics_rate, double sample_period) {
  PhysicsSpec physics;
  physics.rate = physics_rate;
  Plant plant(s.vehicle, s.environment, physics, 1);
  const double h = plant.substep();
  const long per_sample = StepsPer(sample_period, h);
  const long steps = std::lround(s.duration / h);
  std::vector<Sample> out{{0.0, ToVec12(plant.State())}};
  for (long i = 0; i < steps; ++i) {
    const ReferenceInputs in = s.inputs(static_cast<double>(i) * h);
    plant.SetCommand(Eigen::Vector3d(in.thrust, in.rudder, in.stern));
    plant.Advance(1);
    if ((i + 1) % per_sample == 0) out.push_back({plant.time(), ToVec12(plant.State())});
  }
  return out;
}

std::vector<Sample> RunReference(const Scenario& s, double step, double sample_period) {
  const ReferenceRemus reference(s.vehicle.coefficients, s.environment.water_density,
                                 s.vehicle.actuation.propeller_torque,
                                 s.environment.current.velocity);
  const long per_sample = StepsPer(sample_period, step);
  std::vector<Sample> out{{0.0, ToVec12(s.vehicle.initial.ToState())}};
  long i = 0;
  reference.Simulate(out.front().x, s.duration, step, s.inputs, [&](double t, const Vec12& x) {
    if (++i % per_sample == 0) out.push_back({t, x});
  });
  return out;
}

double MeanOver(const std::vector<Sample>& samples, int index, double from, double to) {
  double sum = 0.0;
  int n = 0;
  for (const Sample& s : samples) {
    if (s.t >= from - 1e-9 && s.t <= to + 1e-9) {
      sum += s.x[index];
      ++n;
    }
  }
  if (n == 0) throw std::invalid_argument("MeanOver: empty window");
  return sum / n;
}

const Sample& SampleAt(const std::vector<Sample>& samples, double t) {
  for (const Sample& s : samples) {
    if (std::abs(s.t - t) < 1e-9) return s;
  }
  throw std::invalid_argument("SampleAt: no sample at that time");
}

}  // namespace auvsim::testing
