// GP model files: bit-exact round trip, clear errors for corrupt and truncated files.

#include <filesystem>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "control/gp/gp_error.h"
#include "control/gp/gp_model_io.h"
#include "control/gp/seeded_uniform.h"

namespace auvsim {
namespace {

GpModel TrainSmallModel(GpApproximation approximation) {
  std::mt19937 generator(5);
  Eigen::MatrixXd x(80, 2);
  Eigen::MatrixXd y(80, 2);
  for (int i = 0; i < 80; ++i) {
    x(i, 0) = 3.0 * SeededUniform(&generator);
    x(i, 1) = 0.1 * SeededUniform(&generator) - 0.05;
    y(i, 0) = std::sin(x(i, 0)) + 20.0 * x(i, 1);
    y(i, 1) = x(i, 0) * x(i, 1) + 0.01 * SeededUniform(&generator);
  }
  GpTrainingOptions options;
  options.approximation = approximation;
  options.inducing_points = 25;
  options.fit.restarts = 2;
  return TrainGpModel(x, y, {"u", "delta_r"}, {"du", "dr"}, options);
}

std::string Serialized(const GpModel& model) {
  std::ostringstream out;
  WriteGpModel(model, out);
  return out.str();
}

std::string ReadError(const std::string& text) {
  std::istringstream in(text);
  try {
    ReadGpModel(in, "test.gp");
  } catch (const GpError& error) {
    return error.what();
  }
  return "";
}

class GpModelIoTest : public ::testing::TestWithParam<GpApproximation> {};

TEST_P(GpModelIoTest, RoundTripPredictsBitIdentically) {
  const GpModel model = TrainSmallModel(GetParam());
  const std::filesystem::path path =
      std::filesystem::path(AUVSIM_BINARY_DIR) /
      (GetParam() == GpApproximation::kExact ? "gp_io_exact.gp" : "gp_io_fitc.gp");
  SaveGpModel(model, path.string());
  const GpModel loaded = LoadGpModel(path.string());
  std::filesystem::remove(path);

  EXPECT_EQ(Serialized(loaded), Serialized(model));
  EXPECT_EQ(loaded.data().input_names, model.data().input_names);
  EXPECT_EQ(loaded.data().output_names, model.data().output_names);
  std::mt19937 generator(9);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector2d q(3.5 * SeededUniform(&generator) - 0.25,
                            0.12 * SeededUniform(&generator) - 0.06);
    Eigen::VectorXd mean_a, mean_b;
    Eigen::MatrixXd jacobian_a, jacobian_b;
    model.PredictMean(q, &mean_a, &jacobian_a);
    loaded.PredictMean(q, &mean_b, &jacobian_b);
    EXPECT_EQ(mean_a, mean_b);  // bit-exact, not approximately equal
    EXPECT_EQ(jacobian_a, jacobian_b);
    EXPECT_EQ(model.PredictVariance(q, true), loaded.PredictVariance(q, true));
  }
}

INSTANTIATE_TEST_SUITE_P(Approximations, GpModelIoTest,
                         ::testing::Values(GpApproximation::kExact, GpApproximation::kFitc));

TEST(GpModelIoErrorTest, TruncatedFileSaysSo) {
  const std::string text = Serialized(TrainSmallModel(GpApproximation::kFitc));
  // Cut after a complete line in the middle of the training points, and inside a line.
  const std::size_t cut = text.find('\n', text.size() / 2) + 1;
  EXPECT_NE(ReadError(text.substr(0, cut)).find("ends early"), std::string::npos);
  const std::string mid_line = ReadError(text.substr(0, cut + 5));
  EXPECT_NE(mid_line.find("test.gp"), std::string::npos) << mid_line;
  EXPECT_NE(mid_line.find("needs"), std::string::npos) << mid_line;
  // Without the closing 'end' line.
  EXPECT_NE(ReadError(text.substr(0, text.rfind("end"))).find("ends early"), std::string::npos);
}

TEST(GpModelIoErrorTest, CorruptContentNamesTheLine) {
  const std::string text = Serialized(TrainSmallModel(GpApproximation::kExact));
  EXPECT_NE(ReadError("hello world\n" + text).find("not an auvsim GP model"), std::string::npos);
  std::string bumped = text;
  bumped.replace(0, text.find('\n'), "auvsim-gp-model 2");
  EXPECT_NE(ReadError(bumped).find("unsupported version 2"), std::string::npos);

  std::string garbled = text;
  const std::size_t scale = garbled.find("input_scale ") + 12;
  garbled.replace(scale, garbled.find(' ', scale) - scale, "1.5x");
  const std::string error = ReadError(garbled);
  EXPECT_NE(error.find("line 6"), std::string::npos) << error;
  EXPECT_NE(error.find("'1.5x' is not a number"), std::string::npos) << error;

  std::string negative_scale = text;
  negative_scale.replace(scale, negative_scale.find(' ', scale) - scale, "-1");
  EXPECT_NE(ReadError(negative_scale).find("inconsistent"), std::string::npos);

  EXPECT_THROW(LoadGpModel("/nonexistent/dir/model.gp"), GpError);
}

}  // namespace
}  // namespace auvsim
