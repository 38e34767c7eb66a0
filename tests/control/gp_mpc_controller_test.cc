// GP-MPC (control/gp/gp_mpc_controller.h): with a learned residual the MPC's one-step
// prediction is closer to a mismatched plant than the nominal model, and the gp_mpc controller
// trains or loads its GP, solves, reports "gp" metrics and rejects unusable model files.

#include <cmath>
#include <filesystem>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "control/controller.h"
#include "control/depth_autopilot.h"
#include "control/gp/gp_model_io.h"
#include "control/gp/gp_mpc_controller.h"
#include "control/gp/gp_residual_model.h"
#include "control/gp/residual_training.h"
#include "control/gp/seeded_uniform.h"
#include "control/models/horizontal_model.h"
#include "control/models/model_coefficients.h"
#include "engine/plant/measurement_noise.h"
#include "engine/plant/plant.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

World LoadWorld(const std::string& relative, const std::vector<std::string>& overrides = {}) {
  World world;
  world.file = std::filesystem::path(AUVSIM_SOURCE_DIR) / relative;
  world.spec = LoadWorldFile(world.file, overrides).spec;
  return world;
}

struct Transition {
  Eigen::VectorXd x, u, x_next;  // horizontal-model coordinates
};

Eigen::VectorXd HorizontalState(const VehicleState& s) {
  Eigen::VectorXd x(6);
  x << s.nu[0], s.nu[1], s.nu[5], s.position.x(), s.position.y(), s.euler.z();
  return x;
}

// Random piecewise-constant thrust and rudder on `vehicle` (stern planes hold the depth), one
// transition per 0.1 s period. `measured` adds the world's measurement noise to both states.
std::vector<Transition> Excite(const WorldSpec& spec, const VehicleSpec& vehicle, double seconds,
                               unsigned seed, bool measured) {
  Plant plant(vehicle, spec.environment, spec.physics, seed);
  MeasurementNoise noise(spec.noise.measurement_variance, seed + 1);
  const ActuationSpec& a = vehicle.actuation;
  const DepthAutopilot autopilot(vehicle.initial.z, a.stern.min, a.stern.max);
  const double period = spec.controller.period;
  const int substeps = static_cast<int>(std::lround(period * spec.physics.rate));
  std::mt19937 generator(seed);
  Eigen::VectorXd u(2);
  double hold_until = -1.0;
  auto observe = [&](const VehicleState& s) { return measured ? noise.Apply(s) : s; };
  VehicleState now = observe(plant.State());
  std::vector<Transition> out;
  for (int k = 0; k * period < seconds; ++k) {
    if (k * period >= hold_until) {
      u << a.thrust.min + SeededUniform(&generator) * (a.thrust.max - a.thrust.min),
          a.rudder.min + SeededUniform(&generator) * (a.rudder.max - a.rudder.min);
      hold_until = k * period + 2.0 + 6.0 * SeededUniform(&generator);
    }
    plant.SetCommand((Eigen::VectorXd(3) << u, autopilot.SternPlane(now)).finished());
    const Eigen::VectorXd x = HorizontalState(now);
    plant.Advance(substeps);
    now = observe(plant.State());
    out.push_back({x, u, HorizontalState(now)});
  }
  return out;
}

// A fouled hull: the plant has 60 % more quadratic drag in surge, sway and yaw than the
// nominal model the MPC predicts with. GP trained on noisy measurements (variance 1e-5, as the
// paper), evaluated against the noise-free plant on held-out excitation. Tolerance: the GP must
// be closer to the plant in every velocity component, and remove at least half of the nominal
// model's RMS one-step error where that error exceeds the measurement noise std (below it, the
// training targets are noise dominated: here sway, nominal RMS ~1.5 mm/s vs noise 3.2 mm/s).
TEST(GpMpcPredictionTest, GpResidualPredictsAFouledPlantBetterThanTheNominalModel) {
  const World world = LoadWorld("worlds/paper/static_c.yaml");
  const WorldSpec& spec = world.spec;
  VehicleSpec fouled = spec.vehicle;
  fouled.coefficients.Xuu *= 1.6;
  fouled.coefficients.Yvv *= 1.6;
  fouled.coefficients.Nrr *= 1.6;
  const HorizontalModel nominal(
      DensityScaled(spec.vehicle.coefficients, spec.environment.water_density),
      spec.controller.period);

  const std::vector<Transition> train = Excite(spec, fouled, 120.0, 1, true);
  const ResidualLayout layout = ResidualLayoutFor("horizontal");
  const int n = static_cast<int>(train.size());
  Eigen::MatrixXd z(n, 5), d(n, 3);
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd next(6);
    nominal.Step(train[i].x.data(), train[i].u.data(), next.data());
    z.row(i) << train[i].x.head<3>().transpose(), train[i].u.transpose();
    d.row(i) = (train[i].x_next.head<3>() - next.head<3>()).transpose();
  }
  GpTrainingOptions options;
  options.inducing_points = 60;
  options.fit.restarts = 1;
  const auto gp = std::make_shared<const GpModel>(
      TrainGpModel(z, d, layout.input_names, layout.output_names, options));
  const GpResidualModel<HorizontalModel> learned(nominal, gp, layout.gp_inputs,
                                                 layout.velocity_indices);

  Eigen::Vector3d nominal_sq = Eigen::Vector3d::Zero(), learned_sq = Eigen::Vector3d::Zero();
  const std::vector<Transition> test = Excite(spec, fouled, 60.0, 7, false);
  for (const Transition& t : test) {
    Eigen::VectorXd a(6), b(6);
    nominal.Step(t.x.data(), t.u.data(), a.data());
    learned.Step(t.x.data(), t.u.data(), b.data());
    nominal_sq += (a.head<3>() - t.x_next.head<3>()).cwiseAbs2();
    learned_sq += (b.head<3>() - t.x_next.head<3>()).cwiseAbs2();
  }
  const double noise_std = std::sqrt(spec.noise.measurement_variance);
  for (int i = 0; i < 3; ++i) {
    const double nominal_rms = std::sqrt(nominal_sq[i] / test.size());
    const double learned_rms = std::sqrt(learned_sq[i] / test.size());
    const double factor = nominal_rms > noise_std ? 0.5 : 1.0;
    EXPECT_LT(learned_rms, factor * nominal_rms)
        << layout.output_names[i] << ": nominal RMS " << nominal_rms << ", with GP " << learned_rms
        << ", measurement noise std " << noise_std;
  }
}

// Small GP sizes keep the in-run training short; the behaviour checked does not depend on them.
const std::vector<std::string> kSmallGp = {
    "controller.gp.training_points=150", "controller.gp.inducing_points=30",
    "controller.gp.restarts=1", "controller.gp.excitation_duration=40"};

ControlRequest InitialRequest(const World& world) {
  Plant plant(world.spec.vehicle, world.spec.environment, world.spec.physics, 1);
  ControlRequest request;
  request.measured = plant.State();
  request.applied = Eigen::VectorXd::Zero(3);
  return request;
}

TEST(GpMpcControllerTest, TrainsInRunSolvesAndReportsGpMetrics) {
  const World world = LoadWorld("worlds/gp/static_c_current_gp_mpc.yaml", kSmallGp);
  std::unique_ptr<Controller> controller = MakeController(world);
  const ControlResult result = controller->Compute(InitialRequest(world));
  ASSERT_EQ(result.command.size(), 3);
  EXPECT_TRUE(result.command.allFinite());
  EXPECT_EQ(result.predicted_positions.size(), world.spec.controller.mpc.horizon + 1u);
  std::map<std::string, std::map<std::string, double>> metrics;
  controller->ReportMetrics(&metrics);
  EXPECT_EQ(metrics["mpc"]["solves"], 1);
  EXPECT_EQ(metrics["mpc"]["failures"], 0);
  EXPECT_EQ(metrics["gp"]["training_points"], 150);
  EXPECT_EQ(metrics["gp"]["inducing_points"], 30);
  EXPECT_EQ(metrics["gp"]["loaded"], 0);
  EXPECT_GT(metrics["gp"]["fit_ms"], 0);
  EXPECT_GT(metrics["gp"]["hyperparameters.dv.sf"], 0);
  EXPECT_GT(metrics["gp"]["hyperparameters.dr.l.rudder"], 0);
}

TEST(GpMpcControllerTest, LoadsAModelFileAndRejectsUnusableOnes) {
  const World trained = LoadWorld("worlds/gp/static_c_current_gp_mpc.yaml", kSmallGp);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gp_mpc_test";
  std::filesystem::create_directories(dir);
  const std::string good = (dir / "horizontal.gp").string();
  SaveGpModel(TrainResidualModel(trained, trained.spec.controller.gp), good);

  std::vector<std::string> overrides = kSmallGp;
  overrides.push_back("controller.gp.model=" + good);
  const World world = LoadWorld("worlds/gp/static_c_current_gp_mpc.yaml", overrides);
  std::unique_ptr<Controller> controller = MakeController(world);
  EXPECT_TRUE(controller->Compute(InitialRequest(world)).command.allFinite());
  std::map<std::string, std::map<std::string, double>> metrics;
  controller->ReportMetrics(&metrics);
  EXPECT_EQ(metrics["gp"]["loaded"], 1);
  EXPECT_EQ(metrics["gp"]["training_points"], 150);

  // A GP for the 3-D model does not fit the horizontal MPC.
  const ResidualLayout layout_3d = ResidualLayoutFor("3d");
  std::mt19937 generator(5);
  Eigen::MatrixXd z(40, 8), d(40, 5);
  for (int i = 0; i < z.size(); ++i) z.data()[i] = SeededUniform(&generator);
  for (int i = 0; i < d.size(); ++i) d.data()[i] = SeededUniform(&generator);
  GpTrainingOptions options;
  options.inducing_points = 10;
  options.fit.restarts = 1;
  const std::string wrong = (dir / "3d.gp").string();
  SaveGpModel(TrainGpModel(z, d, layout_3d.input_names, layout_3d.output_names, options), wrong);
  overrides.back() = "controller.gp.model=" + wrong;
  try {
    MakeController(LoadWorld("worlds/gp/static_c_current_gp_mpc.yaml", overrides));
    ADD_FAILURE() << "a 3-D GP was accepted by the horizontal MPC";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("needs (u v r thrust rudder)"), std::string::npos)
        << e.what();
  }

  overrides.back() = "controller.gp.model=" + (dir / "missing.gp").string();
  try {
    MakeController(LoadWorld("worlds/gp/static_c_current_gp_mpc.yaml", overrides));
    ADD_FAILURE() << "a missing model file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not load"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace auvsim
