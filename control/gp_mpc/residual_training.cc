#include "control/gp_mpc/residual_training.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <stdexcept>

#include "control/depth_autopilot.h"
#include "control/gp/seeded_uniform.h"
#include "control/models/prediction_model_registry.h"
#include "engine/common/assert.h"
#include "engine/sim/simulation.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

// What one excitation step commands: the plant command and the model input it stands for.
struct Excitation {
  Eigen::VectorXd command;
  Eigen::VectorXd model_input;
};

// Called every period with the measured state; `draw` is true when a new random hold starts.
using Exciter = std::function<Excitation(const VehicleState&, bool draw, std::mt19937*)>;

// The actuator's limit, narrowed by the MPC's bound when the world gives one (as the MPC does).
double Bound(const LimitSpec& actuator, const Eigen::VectorXd& mpc_bound, int i, bool lower) {
  double value = lower ? actuator.min : actuator.max;
  if (mpc_bound.size() > i) {
    value = lower ? std::max(value, mpc_bound[i]) : std::min(value, mpc_bound[i]);
  }
  return value;
}

template <class Model>
ResidualSampler::NominalStep StepOf(const Model& model) {
  return [model](const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
    Eigen::VectorXd next(Model::kNx);
    model.Step(x.data(), u.data(), next.data());
    return next;
  };
}

double Uniform(double lo, double hi, std::mt19937* generator) {
  return lo + SeededUniform(generator) * (hi - lo);
}

// Thrust, rudder (and stern) held at uniform random values within the bounds; the stern planes
// hold the initial depth with DepthAutopilot (3-D: plus a random offset, half the range).
Exciter UnderactuatedExciter(const World& world, int inputs) {
  const WorldSpec& spec = world.spec;
  const MpcSpec& mpc = spec.controller.mpc;
  const ActuationSpec& a = spec.vehicle.actuation;
  std::vector<LimitSpec> limits = {a.thrust, a.rudder, a.stern};
  Eigen::VectorXd lo(inputs), hi(inputs);
  for (int i = 0; i < inputs; ++i) {
    lo[i] = Bound(limits[i], mpc.input_min, i, true);
    hi[i] = Bound(limits[i], mpc.input_max, i, false);
  }
  const DepthAutopilot autopilot(spec.vehicle.initial.z, a.stern.min, a.stern.max);
  auto held = std::make_shared<Eigen::VectorXd>(lo);
  auto stern_offset = std::make_shared<double>(0.0);
  return [=](const VehicleState& measured, bool draw, std::mt19937* generator) {
    if (draw) {
      for (int i = 0; i < inputs; ++i) (*held)[i] = Uniform(lo[i], hi[i], generator);
      if (inputs == 3) *stern_offset = 0.5 * ((*held)[2] - 0.5 * (a.stern.min + a.stern.max));
    }
    Excitation out;
    out.command.resize(3);
    const double stern =
        std::clamp(autopilot.SternPlane(measured) + *stern_offset, a.stern.min, a.stern.max);
    out.command << (*held)[0], (*held)[1], stern;
    // The model input is the command, as in the MPC (rate limits become part of the residual).
    out.model_input = out.command.head(inputs);
    return out;
  };
}

// Tracking model: random velocity and attitude targets uniform over the MPC's state bounds (the
// operating range; unbounded entries use `fallback`, the heading is free), reached by saturated
// proportional acceleration commands inside its input bounds, through the MPC's inversion.
Exciter TrackingExciter(const World& world) {
  const MpcSpec& mpc = world.spec.controller.mpc;
  constexpr double kVelocityGain = 1.0;  // 1/s
  constexpr double kAttitudeGain = 0.5;  // 1/s
  auto target_range = [&](int i, double fallback) {
    double lo = mpc.state_min.size() ? mpc.state_min[i] : -fallback;
    double hi = mpc.state_max.size() ? mpc.state_max[i] : fallback;
    lo = std::isfinite(lo) ? lo : -fallback;
    hi = std::isfinite(hi) ? hi : fallback;
    return std::pair<double, double>(lo, hi);
  };
  const Eigen::VectorXd lo = mpc.input_min, hi = mpc.input_max;
  const auto inversion = std::make_shared<TrackingInversion>(world.spec);
  // Targets: u v w r, then roll and pitch angles (p and q follow the attitude targets).
  auto targets = std::make_shared<Eigen::VectorXd>(Eigen::VectorXd::Zero(6));
  return [=](const VehicleState& measured, bool draw, std::mt19937* generator) {
    Eigen::VectorXd& target = *targets;
    if (draw) {
      const int indices[6] = {kU, kV, kW, kR, kPhi, kTheta};
      const double fallback[6] = {1.5, 0.5, 0.5, 0.5, 0.3, 0.5};
      for (int i = 0; i < 6; ++i) {
        const auto [a, b] = target_range(indices[i], fallback[i]);
        target[i] = Uniform(a, b, generator);
      }
    }
    const Vec6& nu = measured.nu;
    Vec6 wanted;
    wanted << target[0], target[1], target[2], kAttitudeGain * (target[4] - measured.euler.x()),
        kAttitudeGain * (target[5] - measured.euler.y()), target[3];
    Vec6 accel = kVelocityGain * (wanted - nu);
    accel = accel.cwiseMax(lo).cwiseMin(hi);
    Excitation out;
    out.command = inversion->Command(accel, measured);
    out.model_input = accel;
    return out;
  };
}

Exciter MakeExciter(const World& world) {
  const PredictionModelInfo& model = InfoOf(world.spec.controller.mpc.model);
  if (model.input_kind == ModelInputKind::kBodyAccelerations) return TrackingExciter(world);
  return UnderactuatedExciter(world, model.inputs());
}

}  // namespace

ResidualLayout ResidualLayoutFor(PredictionModel mpc_model) {
  const PredictionModelInfo& model = InfoOf(mpc_model);
  const std::vector<std::string_view> states = model.StateNames();
  ResidualLayout layout;
  layout.velocity_indices = model.residual_velocities;
  layout.gp_inputs = layout.velocity_indices;
  for (int i = 0; i < model.inputs(); ++i) layout.gp_inputs.push_back(model.states() + i);
  for (int v : layout.velocity_indices) layout.input_names.emplace_back(states[v]);
  for (std::string_view input : model.input_names) layout.input_names.emplace_back(input);
  for (int v : layout.velocity_indices) layout.output_names.push_back("d" + std::string(states[v]));
  return layout;
}

ResidualSampler::ResidualSampler(const World& world)
    : layout_(ResidualLayoutFor(world.spec.controller.mpc.model)) {
  const PredictionModel model = world.spec.controller.mpc.model;
  AUVSIM_ASSERT(world.spec.vehicle.actuation.kind == InfoOf(model).actuation,
                "the loader matched controller.mpc.model to vehicle.actuation.kind");
  state_ = [model](const VehicleState& s) { return ModelStateOf(model, s); };
  step_ = WithNominalModel(world.spec, [](const auto& nominal) { return StepOf(nominal); });
}

void ResidualSampler::Sample(const VehicleState& from, const Eigen::VectorXd& model_input,
                             const VehicleState& to, Eigen::VectorXd* z, Eigen::VectorXd* d) const {
  const Eigen::VectorXd x = state_(from);
  const Eigen::VectorXd x_next = state_(to);
  const Eigen::VectorXd nominal = step_(x, model_input);
  const std::vector<int>& velocities = layout_.velocity_indices;
  const auto nv = static_cast<Eigen::Index>(velocities.size());
  z->resize(nv + model_input.size());
  d->resize(nv);
  for (Eigen::Index i = 0; i < nv; ++i) {
    const int s = velocities[static_cast<std::size_t>(i)];
    (*z)[i] = x[s];
    (*d)[i] = x_next[s] - nominal[s];
  }
  z->tail(model_input.size()) = model_input;
}

ResidualDataSet CollectResidualData(const World& world, const GpSpec& gp,
                                    const ResidualExcitationOptions& excitation) {
  if (!(excitation.min_hold > 0.0 && excitation.max_hold >= excitation.min_hold)) {
    throw std::runtime_error("GP excitation hold times must satisfy 0 < min_hold <= max_hold");
  }
  const ResidualSampler sampler(world);
  const Exciter excite = MakeExciter(world);
  const WorldSpec& spec = world.spec;
  const double period = spec.controller.period;
  const int steps = static_cast<int>(gp.excitation_duration / period);
  AUVSIM_ASSERT(steps >= 2, "the loader checked that gp.excitation_duration spans two periods");

  SimulationOptions options;
  options.duration = steps * period;
  options.stop_at_goal = false;
  options.record = false;
  Simulation simulation(world, nullptr, options);
  simulation.Reset(
      SimulationSeeds{spec.noise.seed + excitation.seed, spec.noise.seed + excitation.seed + 1});
  std::mt19937 generator(excitation.seed);

  double hold_until = -1.0;
  std::vector<Eigen::VectorXd> rows_in, rows_out;
  VehicleState measured = simulation.measured_state();
  for (int k = 0; k < steps; ++k) {
    const double t = k * period;
    const bool draw = t >= hold_until;
    const Excitation e = excite(measured, draw, &generator);
    if (draw) {
      hold_until = t + excitation.min_hold +
                   SeededUniform(&generator) * (excitation.max_hold - excitation.min_hold);
    }
    simulation.Step(e.command);
    if (!simulation.metrics().fault.empty()) {
      throw std::runtime_error("GP excitation: " + simulation.metrics().fault);
    }
    const VehicleState next_measured = simulation.measured_state();
    Eigen::VectorXd z, d;
    sampler.Sample(measured, e.model_input, next_measured, &z, &d);
    rows_in.push_back(z);
    rows_out.push_back(d);
    measured = next_measured;
  }

  const int n = static_cast<int>(rows_in.size());
  const int keep = std::min(n, gp.training_points);
  ResidualDataSet data;
  data.inputs.resize(keep, rows_in.front().size());
  data.residuals.resize(keep, rows_out.front().size());
  for (int i = 0; i < keep; ++i) {
    const int source = static_cast<int>((static_cast<long>(i) * n) / keep);  // evenly spaced
    data.inputs.row(i) = rows_in[source].transpose();
    data.residuals.row(i) = rows_out[source].transpose();
  }
  data.layout = sampler.layout();
  return data;
}

GpModel TrainResidualModel(const World& world, const GpSpec& gp,
                           const ResidualExcitationOptions& excitation, GpTrainingReport* report) {
  const ResidualDataSet data = CollectResidualData(world, gp, excitation);
  GpTrainingOptions options;
  options.approximation = GpApproximation::kFitc;
  options.inducing_points = gp.inducing_points;
  options.fit.restarts = gp.restarts;
  options.seed = excitation.seed;
  return TrainGpModel(data.inputs, data.residuals, data.layout.input_names,
                      data.layout.output_names, options, report);
}

}  // namespace auvsim
