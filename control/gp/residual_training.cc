#include "control/gp/residual_training.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

#include "control/depth_autopilot.h"
#include "control/gp/seeded_uniform.h"
#include "control/models/horizontal_model.h"
#include "control/models/model_3d.h"
#include "control/models/model_coefficients.h"
#include "engine/plant/measurement_noise.h"
#include "engine/plant/plant.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

// How one prediction model sees the plant: state extraction and nominal step.
struct ModelAdapter {
  ResidualLayout layout;
  Eigen::VectorXd input_min, input_max;
  std::function<Eigen::VectorXd(const VehicleState&)> state;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&, const Eigen::VectorXd&)> step;
};

// The actuator's limit, narrowed by the MPC's bound when the world gives one (as the MPC does).
double Bound(const LimitSpec& actuator, const Eigen::VectorXd& mpc_bound, int i, bool lower) {
  double value = lower ? actuator.min : actuator.max;
  if (mpc_bound.size() > i) {
    value = lower ? std::max(value, mpc_bound[i]) : std::min(value, mpc_bound[i]);
  }
  return value;
}

ModelAdapter MakeAdapter(const World& world) {
  const VehicleSpec& vehicle = world.spec.vehicle;
  const MpcSpec& mpc = world.spec.controller.mpc;
  if (vehicle.actuation.kind != "underactuated") {
    throw std::runtime_error("GP residual training supports underactuated vehicles only");
  }
  const Remus100Coefficients coeffs =
      DensityScaled(vehicle.coefficients, world.spec.environment.water_density);
  const double period = world.spec.controller.period;
  const ActuationSpec& a = vehicle.actuation;
  ModelAdapter adapter;
  adapter.layout = ResidualLayoutFor(mpc.model);
  std::vector<LimitSpec> limits = {a.thrust, a.rudder};
  if (mpc.model == "horizontal") {
    const HorizontalModel model(coeffs, period);
    adapter.state = [](const VehicleState& s) {
      Eigen::VectorXd x(6);
      x << s.nu[0], s.nu[1], s.nu[5], s.position.x(), s.position.y(), s.euler.z();
      return x;
    };
    adapter.step = [model](const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
      Eigen::VectorXd next(HorizontalModel::kNx);
      model.Step(x.data(), u.data(), next.data());
      return next;
    };
  } else if (mpc.model == "3d") {
    const Model3d model(coeffs, period);
    limits.push_back(a.stern);
    adapter.state = [](const VehicleState& s) {
      Eigen::VectorXd x(10);
      x << s.nu[0], s.nu[1], s.nu[2], s.nu[4], s.nu[5], s.position, s.euler.y(), s.euler.z();
      return x;
    };
    adapter.step = [model](const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
      Eigen::VectorXd next(Model3d::kNx);
      model.Step(x.data(), u.data(), next.data());
      return next;
    };
  }
  const int inputs = static_cast<int>(limits.size());
  adapter.input_min.resize(inputs);
  adapter.input_max.resize(inputs);
  for (int i = 0; i < inputs; ++i) {
    adapter.input_min[i] = Bound(limits[i], mpc.input_min, i, true);
    adapter.input_max[i] = Bound(limits[i], mpc.input_max, i, false);
  }
  return adapter;
}

}  // namespace

ResidualLayout ResidualLayoutFor(const std::string& mpc_model) {
  ResidualLayout layout;
  std::vector<std::string> velocities, inputs;
  int nx = 0;
  if (mpc_model == "horizontal") {  // x = [u v r x y psi], u = [T delta_r]
    nx = HorizontalModel::kNx;
    layout.velocity_indices = {0, 1, 2};
    velocities = {"u", "v", "r"};
    inputs = {"thrust", "rudder"};
  } else if (mpc_model == "3d") {  // x = [u v w q r x y z theta psi], u = [T delta_r delta_s]
    nx = Model3d::kNx;
    layout.velocity_indices = {0, 1, 2, 3, 4};
    velocities = {"u", "v", "w", "q", "r"};
    inputs = {"thrust", "rudder", "stern"};
  } else {
    throw std::runtime_error(
        "GP residual learning supports controller.mpc.model horizontal and "
        "3d, not '" +
        mpc_model + "'");
  }
  layout.gp_inputs = layout.velocity_indices;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    layout.gp_inputs.push_back(nx + static_cast<int>(i));
  }
  layout.input_names = velocities;
  layout.input_names.insert(layout.input_names.end(), inputs.begin(), inputs.end());
  for (const std::string& v : velocities) layout.output_names.push_back("d" + v);
  return layout;
}

ResidualDataSet CollectResidualData(const World& world, const GpSpec& gp,
                                    const ResidualExcitationOptions& excitation) {
  if (!(excitation.min_hold > 0.0 && excitation.max_hold >= excitation.min_hold)) {
    throw std::runtime_error("GP excitation hold times must satisfy 0 < min_hold <= max_hold");
  }
  const ModelAdapter adapter = MakeAdapter(world);
  const WorldSpec& spec = world.spec;
  const double period = spec.controller.period;
  const int substeps = std::max(1, static_cast<int>(std::lround(period * spec.physics.rate)));
  const int steps = static_cast<int>(gp.excitation_duration / period);
  if (steps < 2) throw std::runtime_error("gp.excitation_duration is shorter than two periods");

  Plant plant(spec.vehicle, spec.environment, spec.physics, spec.noise.seed + excitation.seed);
  MeasurementNoise noise(spec.noise.measurement_variance, spec.noise.seed + excitation.seed + 1);
  const ActuationSpec& a = spec.vehicle.actuation;
  const DepthAutopilot autopilot(spec.vehicle.initial.z, a.stern.min, a.stern.max);
  std::mt19937 generator(excitation.seed);

  const int nu = static_cast<int>(adapter.input_min.size());
  const std::vector<int>& velocity_indices = adapter.layout.velocity_indices;
  const int nv = static_cast<int>(velocity_indices.size());
  Eigen::VectorXd input = adapter.input_min;
  double hold_until = -1.0;
  double stern_offset = 0.0;
  std::vector<Eigen::VectorXd> rows_in, rows_out;
  VehicleState measured = noise.Apply(plant.State());
  for (int k = 0; k < steps; ++k) {
    const double t = k * period;
    if (t >= hold_until) {
      for (int i = 0; i < nu; ++i) {
        input[i] = adapter.input_min[i] +
                   SeededUniform(&generator) * (adapter.input_max[i] - adapter.input_min[i]);
      }
      if (nu == 3) stern_offset = 0.5 * (input[2] - 0.5 * (a.stern.min + a.stern.max));
      hold_until = t + excitation.min_hold +
                   SeededUniform(&generator) * (excitation.max_hold - excitation.min_hold);
    }
    Eigen::VectorXd command(3);
    const double stern =
        std::clamp(autopilot.SternPlane(measured) + stern_offset, a.stern.min, a.stern.max);
    command << input[0], input[1], stern;
    plant.SetCommand(command);
    // The model input is the command, as in the MPC (rate limits become part of the residual).
    const Eigen::VectorXd model_input = command.head(nu);
    const Eigen::VectorXd x = adapter.state(measured);
    plant.Advance(substeps);
    const VehicleState next_measured = noise.Apply(plant.State());
    const Eigen::VectorXd x_next = adapter.state(next_measured);
    const Eigen::VectorXd nominal = adapter.step(x, model_input);
    Eigen::VectorXd z(nv + nu), d(nv);
    for (int i = 0; i < nv; ++i) {
      const int s = velocity_indices[i];
      z[i] = x[s];
      d[i] = x_next[s] - nominal[s];
    }
    z.tail(nu) = model_input;
    rows_in.push_back(z);
    rows_out.push_back(d);
    measured = next_measured;
  }

  const int n = static_cast<int>(rows_in.size());
  const int keep = std::min(n, gp.training_points);
  ResidualDataSet data;
  data.inputs.resize(keep, nv + nu);
  data.residuals.resize(keep, nv);
  for (int i = 0; i < keep; ++i) {
    const int source = static_cast<int>((static_cast<long>(i) * n) / keep);  // evenly spaced
    data.inputs.row(i) = rows_in[source].transpose();
    data.residuals.row(i) = rows_out[source].transpose();
  }
  data.layout = adapter.layout;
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
