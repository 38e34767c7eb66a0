// GP-MPC (control/gp_mpc/gp_mpc_controller.h): with a learned residual the MPC's one-step
// prediction is closer to a mismatched plant than the nominal model, and the gp_mpc controller
// trains or loads its GP, solves, reports "gp" metrics and rejects unusable model files.

#include <cmath>
#include <filesystem>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "control/depth_autopilot.h"
#include "control/gp/gp_model_io.h"
#include "control/gp/seeded_uniform.h"
#include "control/gp_mpc/gp_mpc_controller.h"
#include "control/gp_mpc/gp_residual_model.h"
#include "control/gp_mpc/residual_training.h"
#include "control/models/horizontal_model.h"
#include "control/models/model_coefficients.h"
#include "engine/plant/plant.h"
#include "engine/sim/controller.h"
#include "engine/sim/simulation.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"
#include "tests/support/run_fixture.h"

namespace auvsim {
namespace {

World LoadWorld(const std::string& relative, const std::vector<std::string>& overrides = {}) {
  return CompileWorld(
      LoadWorldFile(std::filesystem::path(AUVSIM_SOURCE_DIR) / relative, overrides));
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
std::vector<Transition> Excite(const World& world, const VehicleSpec& vehicle, double seconds,
                               unsigned seed, bool measured) {
  World plant_world = world;
  plant_world.spec.vehicle = vehicle;
  const WorldSpec& spec = plant_world.spec;
  const double period = spec.controller.period;
  SimulationOptions options;
  options.duration = seconds + period;
  options.stop_at_goal = false;
  options.record = false;
  Simulation simulation(plant_world, nullptr, options);
  simulation.Reset(SimulationSeeds{seed, seed + 1});
  const ActuationSpec& a = vehicle.actuation;
  const DepthAutopilot autopilot(vehicle.initial.z, a.stern.min, a.stern.max);
  std::mt19937 generator(seed);
  Eigen::VectorXd u(2);
  double hold_until = -1.0;
  auto observe = [&] { return measured ? simulation.measured_state() : simulation.state(); };
  VehicleState now = observe();
  std::vector<Transition> out;
  for (int k = 0; k * period < seconds; ++k) {
    if (k * period >= hold_until) {
      u << a.thrust.min + SeededUniform(&generator) * (a.thrust.max - a.thrust.min),
          a.rudder.min + SeededUniform(&generator) * (a.rudder.max - a.rudder.min);
      hold_until = k * period + 2.0 + 6.0 * SeededUniform(&generator);
    }
    const Eigen::VectorXd x = HorizontalState(now);
    simulation.Step((Eigen::VectorXd(3) << u, autopilot.SternPlane(now)).finished());
    now = observe();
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

  const std::vector<Transition> train = Excite(world, fouled, 120.0, 1, true);
  const ResidualLayout layout = ResidualLayoutFor(PredictionModel::kHorizontal);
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
  const std::vector<Transition> test = Excite(world, fouled, 60.0, 7, false);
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
  std::unique_ptr<Controller> controller = MakeGpMpcController(world);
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
  const std::filesystem::path dir = testing::FreshTestDir();
  const std::string good = (dir / "horizontal.gp").string();
  SaveGpModel(TrainResidualModel(trained, trained.spec.controller.gp), good);

  std::vector<std::string> overrides = kSmallGp;
  overrides.push_back("controller.gp.model=" + good);
  const World world = LoadWorld("worlds/gp/static_c_current_gp_mpc.yaml", overrides);
  std::unique_ptr<Controller> controller = MakeGpMpcController(world);
  EXPECT_TRUE(controller->Compute(InitialRequest(world)).command.allFinite());
  std::map<std::string, std::map<std::string, double>> metrics;
  controller->ReportMetrics(&metrics);
  EXPECT_EQ(metrics["gp"]["loaded"], 1);
  EXPECT_EQ(metrics["gp"]["training_points"], 150);

  // A GP for the 3-D model does not fit the horizontal MPC.
  const ResidualLayout layout_3d = ResidualLayoutFor(PredictionModel::k3d);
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
    MakeGpMpcController(LoadWorld("worlds/gp/static_c_current_gp_mpc.yaml", overrides));
    ADD_FAILURE() << "a 3-D GP was accepted by the horizontal MPC";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("needs (u v r thrust rudder)"), std::string::npos)
        << e.what();
  }

  overrides.back() = "controller.gp.model=" + (dir / "missing.gp").string();
  try {
    MakeGpMpcController(LoadWorld("worlds/gp/static_c_current_gp_mpc.yaml", overrides));
    ADD_FAILURE() << "a missing model file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does not load"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// The world's closed loop for `steps` control periods (or until it is over), measured without
// noise as these tests have always stepped it: the controller and its in-run training keep the
// world's noise, the solves see the plant's state.
std::map<std::string, std::map<std::string, double>> RunClosedLoop(
    const World& world, int steps, std::vector<ControlResult>* results = nullptr) {
  World measured_exactly = world;
  measured_exactly.spec.noise.measurement_variance = 0.0;
  Simulation simulation(measured_exactly, MakeGpMpcController(world));
  for (int k = 0; k < steps && !simulation.done(); ++k) {
    simulation.Step();
    EXPECT_TRUE(simulation.last_result().command.allFinite()) << "step " << k;
    if (results) results->push_back(simulation.last_result());
  }
  const RunMetrics& metrics = simulation.Finish();
  EXPECT_TRUE(metrics.fault.empty()) << metrics.fault;
  return metrics.controller_metrics;
}

// The online update rebuilds the posterior on schedule from the run's own transitions.
TEST(GpMpcControllerTest, OnlineUpdateRebuildsThePosteriorEveryNSteps) {
  std::vector<std::string> overrides = kSmallGp;
  overrides.push_back("controller.gp.online.window=15");
  overrides.push_back("controller.gp.online.every=10");
  const World world = LoadWorld("worlds/gp/static_c_current_gp_mpc.yaml", overrides);
  auto metrics = RunClosedLoop(world, 30);
  EXPECT_EQ(metrics["gp"]["online.updates"], 3);  // at steps 10, 20, 30
  EXPECT_EQ(metrics["gp"]["online.failures"], 0);
  EXPECT_EQ(metrics["gp"]["online.window_points"], 15);  // 29 transitions, window of 15
  EXPECT_GT(metrics["gp"]["online.update_ms_median"], 0);
  EXPECT_EQ(metrics["mpc"]["failures"], 0);
  // Off by default: no online metrics.
  const auto plain =
      RunClosedLoop(LoadWorld("worlds/gp/static_c_current_gp_mpc.yaml", kSmallGp), 2);
  EXPECT_EQ(plain.at("gp").count("online.updates"), 0u);
}

// Cautious constraints: with tightening_sigmas the obstacles the NLP sees grow along the
// horizon (GP variance accumulates), and never without it.
TEST(GpMpcControllerTest, TighteningGrowsObstaclesAlongTheHorizon) {
  std::vector<std::string> overrides = kSmallGp;
  overrides.push_back("controller.gp.tightening_sigmas=2");
  const auto cautious =
      RunClosedLoop(LoadWorld("worlds/gp/static_c_current_gp_mpc.yaml", overrides), 5);
  EXPECT_GT(cautious.at("mpc").at("tightening_max_m"), 0.0);
  EXPECT_EQ(cautious.at("mpc").at("failures"), 0);
  const auto plain =
      RunClosedLoop(LoadWorld("worlds/gp/static_c_current_gp_mpc.yaml", kSmallGp), 2);
  EXPECT_EQ(plain.at("mpc").count("tightening_max_m"), 0u);
}

// gp_mpc for the tracking model: the residual GP maps the six velocities and six acceleration
// inputs to six velocity residuals, and the controller solves with it.
// Trains and solves (a cold first 12-state solve took 0.66 s CPU in the sanitizer build).
TEST(GpMpcControllerTest, TrackingModelTrainsAndSolves) {
  const World world = LoadWorld("worlds/gp/track_spiral_fouled_gp_mpc.yaml", kSmallGp);
  std::vector<ControlResult> results;
  auto metrics = RunClosedLoop(world, 3, &results);
  EXPECT_EQ(metrics["mpc"]["failures"], 0);
  EXPECT_EQ(metrics["gp"]["training_points"], 150);
  EXPECT_GT(metrics["gp"]["hyperparameters.du.l.udot"], 0);
  ASSERT_EQ(results.back().model_input.size(), 6);
  EXPECT_EQ(results.back().command.size(), 6);
}

// controller.mpc.nominal_coefficients is what residual training learns against: a fouled plant
// sampled against Prestero's clean hull has a surge residual that exceeds the one against the
// plant's own table by the extra drag, in sign and size.
TEST(GpResidualTrainingTest, ResidualIsMeasuredAgainstTheNominalCoefficients) {
  const World fouled = LoadWorld("worlds/gp/track_spiral_fouled_gp_mpc.yaml", kSmallGp);
  ASSERT_TRUE(fouled.spec.controller.mpc.nominal_coefficients);
  World matched = fouled;
  matched.spec.controller.mpc.nominal_coefficients.reset();  // nominal = the fouled plant
  const ResidualDataSet against_clean = CollectResidualData(fouled, fouled.spec.controller.gp);
  const ResidualDataSet against_plant = CollectResidualData(matched, matched.spec.controller.gp);
  // Extra surge drag dX = (Xuu_plant - Xuu_nominal) u|u| over one period, through the surge
  // mass (m - Xud): the mean residual at the sampled speeds.
  const Remus100Coefficients& plant = fouled.spec.vehicle.coefficients;
  const Remus100Coefficients& clean = *fouled.spec.controller.mpc.nominal_coefficients;
  const double T = fouled.spec.controller.period;
  const double surge_mass = plant.W / plant.g - plant.Xud;
  double expected = 0.0;
  for (Eigen::Index i = 0; i < against_clean.inputs.rows(); ++i) {
    const double u = against_clean.inputs(i, 0);
    expected += T * (plant.Xuu - clean.Xuu) * u * std::abs(u) / surge_mass;
  }
  expected /= static_cast<double>(against_clean.inputs.rows());
  const double clean_mean = against_clean.residuals.col(0).mean();
  const double plant_mean = against_plant.residuals.col(0).mean();
  // Both data sets share the hold's discretisation residual (the plant's acceleration drifts
  // within the period; ~1e-3 m/s here), so the nominal set's effect is their difference.
  EXPECT_LT(expected, -1e-3);
  EXPECT_NEAR(clean_mean - plant_mean, expected, 0.2 * std::abs(expected))
      << "against the clean hull " << clean_mean << ", against the plant " << plant_mean;
}

// A learned model can make the problem infeasible: here a GP that adds +0.05 m/s of surge per
// step at the surge bound, with the paper's u'_min = 0 (no braking). The GP-MPC then applies
// the nominal MPC's solution, counts and logs it.
TEST(GpMpcControllerTest, FallsBackToTheNominalMpcWhenTheGpMakesTheProblemInfeasible) {
  const ResidualLayout layout = ResidualLayoutFor(PredictionModel::kTracking6Dof);
  std::mt19937 generator(9);
  Eigen::MatrixXd z(80, 12), d(80, 6);
  for (int i = 0; i < 80; ++i) {
    for (int j = 0; j < 12; ++j)
      z(i, j) = (j == 0 ? 1.55 : 0.0) + 0.2 * (SeededUniform(&generator) - 0.5);
    for (int o = 0; o < 6; ++o)
      d(i, o) = (o == 0 ? 0.05 : 0.0) + 1e-4 * (SeededUniform(&generator) - 0.5);
  }
  GpTrainingOptions options;
  options.inducing_points = 20;
  options.fit.restarts = 1;
  const std::filesystem::path dir = testing::FreshTestDir();
  const std::string file = (dir / "push.gp").string();
  SaveGpModel(TrainGpModel(z, d, layout.input_names, layout.output_names, options), file);

  // Ipopt proves infeasibility (or, on a machine slow enough for the CPU-time guard, stops
  // first), and the iterate it stops at must not count as a usable plan either.
  const World world = LoadWorld("worlds/gp/track_spiral_gp_mpc.yaml",
                                {"controller.gp.model=" + file, "vehicle.initial.u=1.55"});
  ASSERT_EQ(world.spec.controller.mpc.input_min[0], 0.0);  // no braking
  std::unique_ptr<Controller> controller = MakeGpMpcController(world);
  ControlRequest request;
  request.measured =
      Plant(world.spec.vehicle, world.spec.environment, world.spec.physics, 1).State();
  request.applied = Eigen::VectorXd::Zero(6);
  const ControlResult result = controller->Compute(request);
  EXPECT_FALSE(result.solve_failed);
  EXPECT_TRUE(result.nominal_fallback);
  // The step's effort (solves.csv) is the failed GP-MPC solve and the nominal one together.
  ASSERT_TRUE(result.solve.has_value());
  EXPECT_GE(result.solve->iterations, 2);
  EXPECT_TRUE(result.command.allFinite());
  std::map<std::string, std::map<std::string, double>> metrics;
  controller->ReportMetrics(&metrics);
  EXPECT_EQ(metrics["mpc"]["failures"], 1);  // the GP-MPC's own solve
  EXPECT_EQ(metrics["gp"]["nominal_fallbacks"], 1);
  bool logged = false;
  for (const std::string& line : controller->DrainLog()) {
    logged = logged || line.find("applying the nominal MPC's solution") != std::string::npos;
  }
  EXPECT_TRUE(logged);
  // The nominal MPC keeps steering for controller.gp.fallback_steps (10) further steps without
  // another GP-MPC attempt.
  ASSERT_EQ(world.spec.controller.gp.fallback_steps, 10);
  for (int k = 0; k < 10; ++k) {
    const ControlResult held = controller->Compute(request);
    EXPECT_FALSE(held.solve_failed);
    EXPECT_TRUE(held.nominal_fallback);
    EXPECT_TRUE(held.solve.has_value());
  }
  metrics.clear();
  controller->ReportMetrics(&metrics);
  EXPECT_EQ(metrics["mpc"]["solves"], 1);
  EXPECT_EQ(metrics["gp"]["nominal_steps"], 11);
  controller->Compute(request);  // the GP-MPC is tried again
  metrics.clear();
  controller->ReportMetrics(&metrics);
  EXPECT_EQ(metrics["mpc"]["solves"], 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace auvsim
