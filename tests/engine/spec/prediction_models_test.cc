#include "engine/spec/prediction_models.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

TEST(PredictionModels, SizesMatchThePaperModels) {
  EXPECT_EQ(InfoOf(PredictionModel::kTracking6Dof).states(), 12);
  EXPECT_EQ(InfoOf(PredictionModel::kTracking6Dof).inputs(), 6);
  EXPECT_EQ(InfoOf(PredictionModel::kHorizontal).states(), 6);
  EXPECT_EQ(InfoOf(PredictionModel::kHorizontal).inputs(), 2);
  EXPECT_EQ(InfoOf(PredictionModel::k3d).states(), 10);
  EXPECT_EQ(InfoOf(PredictionModel::k3d).inputs(), 3);
}

TEST(PredictionModels, StateOrderIsThePapers) {
  using V = std::vector<std::string_view>;
  EXPECT_EQ(InfoOf(PredictionModel::kHorizontal).StateNames(), (V{"u", "v", "r", "x", "y", "psi"}));
  EXPECT_EQ(InfoOf(PredictionModel::k3d).StateNames(),
            (V{"u", "v", "w", "q", "r", "x", "y", "z", "theta", "psi"}));
  EXPECT_EQ(InfoOf(PredictionModel::kTracking6Dof).StateNames(),
            (V{"u", "v", "w", "p", "q", "r", "x", "y", "z", "phi", "theta", "psi"}));
}

TEST(PredictionModels, PositionsAndPlanarity) {
  EXPECT_EQ(InfoOf(PredictionModel::kHorizontal).PositionIndices(), (std::vector<int>{3, 4}));
  EXPECT_TRUE(InfoOf(PredictionModel::kHorizontal).planar());
  EXPECT_EQ(InfoOf(PredictionModel::k3d).PositionIndices(), (std::vector<int>{5, 6, 7}));
  EXPECT_FALSE(InfoOf(PredictionModel::k3d).planar());
  EXPECT_EQ(InfoOf(PredictionModel::kTracking6Dof).PositionIndices(), (std::vector<int>{6, 7, 8}));
  EXPECT_EQ(InfoOf(PredictionModel::k3d).StateIndex("theta"), 8);
  EXPECT_EQ(InfoOf(PredictionModel::kHorizontal).StateIndex("z"), -1);
}

TEST(PredictionModels, EveryRowIsConsistent) {
  const std::vector<std::string_view>& names = EnumNames(PredictionModel{});
  ASSERT_EQ(names.size(), 3u);
  for (size_t i = 0; i < names.size(); ++i) {
    const PredictionModelInfo& info = InfoOf(static_cast<PredictionModel>(i));
    EXPECT_EQ(info.name, names[i]);
    // The yaw is the last state entry of every model (the MPC unwraps it there).
    EXPECT_EQ(info.StateIndex("psi"), info.states() - 1) << info.name;
    for (int v : info.residual_velocities) {
      ASSERT_LT(v, info.states());
      EXPECT_LT(info.vehicle_states[v], 6) << info.name << ": residual entry is no velocity";
    }
    EXPECT_EQ(info.InputBoundsFromActuators(), info.actuation == "underactuated") << info.name;
  }
}

TEST(PredictionModels, LoadedAsEnumAndWrittenByName) {
  const LoadedWorld w = LoadWorldString(
      "vehicle: {actuation: {kind: underactuated}}\n"
      "controller:\n"
      "  kind: mpc\n"
      "  mpc: {model: 3d, Q: [1,1,1,1,1,1,1,1,1,1], R: [1,1,1], S: [1,1,1]}\n",
      "w.yaml");
  EXPECT_EQ(w.spec.controller.mpc.model, PredictionModel::k3d);
  const std::string yaml = WriteWorldYaml(w.spec);
  EXPECT_NE(yaml.find("model: \"3d\""), std::string::npos) << yaml;
  EXPECT_EQ(LoadWorldString(yaml, "resolved.yaml").spec.controller.mpc.model, PredictionModel::k3d);
}

TEST(PredictionModels, UnknownNameListsTheModelsAndSuggestsOne) {
  try {
    LoadWorldString("controller:\n  kind: mpc\n  mpc:\n    model: horizontl\n", "w.yaml");
    FAIL();
  } catch (const SpecError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.key_path(), "controller.mpc.model");
    EXPECT_NE(message.find("w.yaml:4:12"), std::string::npos) << message;
    EXPECT_NE(message.find("tracking_6dof, horizontal, 3d"), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean 'horizontal'"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace auvsim
