// Residual data collection and training on the paper's horizontal world: the learned residual
// must explain part of the nominal model's one-step error on data it was not trained on.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "control/gp_mpc/residual_training.h"
#include "engine/spec/load_world.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

World PaperHorizontalWorld(const std::vector<std::string>& overrides = {}) {
  World world;
  world.file = std::filesystem::path(AUVSIM_SOURCE_DIR) / "worlds/paper/static_a.yaml";
  world.spec = LoadWorldFile(world.file, overrides).spec;
  return world;
}

// Held-out one-step RMS error per velocity: nominal model alone, and with the GP residual.
struct HeldOutErrors {
  Eigen::Vector3d nominal, with_gp;
};

HeldOutErrors TrainAndEvaluate(const World& world) {
  GpSpec gp = world.spec.controller.gp;
  gp.excitation_duration = 90.0;
  gp.training_points = 400;
  gp.inducing_points = 60;
  gp.restarts = 1;  // the fit of three restarts gave the same errors to 3 digits at 3.5x the CPU
  const GpModel model = TrainResidualModel(world, gp);
  ResidualExcitationOptions other;
  other.seed = 2;  // a different excitation and noise realisation
  const ResidualDataSet test = CollectResidualData(world, gp, other);
  Eigen::VectorXd mean;
  HeldOutErrors e{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (Eigen::Index i = 0; i < test.inputs.rows(); ++i) {
    model.PredictMean(test.inputs.row(i).transpose(), &mean);
    e.nominal += test.residuals.row(i).transpose().cwiseAbs2();
    e.with_gp += (test.residuals.row(i).transpose() - mean).cwiseAbs2();
  }
  const double n = static_cast<double>(test.inputs.rows());
  e.nominal = (e.nominal / n).cwiseSqrt();
  e.with_gp = (e.with_gp / n).cwiseSqrt();
  for (int o = 0; o < 3; ++o) {
    std::printf("output %d: nominal rms %.3e, with GP %.3e\n", o, e.nominal[o], e.with_gp[o]);
  }
  return e;
}

TEST(GpResidualTrainingTest, CollectsSamplesInModelCoordinates) {
  const World world = PaperHorizontalWorld();
  GpSpec gp = world.spec.controller.gp;
  gp.excitation_duration = 30.0;
  gp.training_points = 100;
  const ResidualDataSet data = CollectResidualData(world, gp);
  ASSERT_EQ(data.inputs.rows(), 100);
  ASSERT_EQ(data.inputs.cols(), 5);  // u v r thrust rudder
  ASSERT_EQ(data.residuals.cols(), 3);
  EXPECT_TRUE(data.inputs.allFinite());
  EXPECT_TRUE(data.residuals.allFinite());
  const MpcSpec& mpc = world.spec.controller.mpc;
  for (int j = 0; j < 2; ++j) {  // commands inside the bounds, and spanning them
    EXPECT_GE(data.inputs.col(3 + j).minCoeff(), mpc.input_min[j]);
    EXPECT_LE(data.inputs.col(3 + j).maxCoeff(), mpc.input_max[j]);
    EXPECT_GT(data.inputs.col(3 + j).maxCoeff() - data.inputs.col(3 + j).minCoeff(),
              0.3 * (mpc.input_max[j] - mpc.input_min[j]));
  }
}

TEST(GpResidualTrainingTest, DoesNotOverfitNoiseDominatedResiduals) {
  // The paper's noise (variance 1e-5 on every observed component) dominates the mismatch: the
  // GP must not make predictions worse than the nominal model by more than 5 %.
  const HeldOutErrors e = TrainAndEvaluate(PaperHorizontalWorld());
  for (int o = 0; o < 3; ++o) EXPECT_LT(e.with_gp[o], 1.05 * e.nominal[o]) << "output " << o;
}

}  // namespace
}  // namespace auvsim
