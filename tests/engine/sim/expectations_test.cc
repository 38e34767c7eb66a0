#include "engine/sim/expectations.h"

#include <filesystem>

#include <gtest/gtest.h>

namespace auvsim {
namespace {

class ExpectationsTest : public ::testing::Test {
 protected:
  ExpectationsTest() : trajectory_({"t", "u"}) {
    for (int i = 0; i <= 10; ++i) {
      const double row[] = {static_cast<double>(i), 1.0 + 0.1 * i};
      trajectory_.Append(row);
    }
    metrics_.completed = true;
  }

  const ExpectationResult& Only(const ExpectSpec& expect) {
    results_ = EvaluateExpectations(expect, metrics_, trajectory_);
    EXPECT_EQ(results_.size(), 1u);
    return results_.front();
  }

  TrajectoryTable trajectory_;
  RunMetrics metrics_;
  std::vector<ExpectationResult> results_;
};

TEST_F(ExpectationsTest, StateStatisticsOverAWindow) {
  ExpectSpec expect;
  StateExpectationSpec e;
  e.variable = "u";
  e.from = 2;
  e.to = 4;
  e.min = 1.29;
  e.max = 1.31;
  expect.states = {e};
  EXPECT_TRUE(Only(expect).ok);  // mean of 1.2, 1.3, 1.4
  EXPECT_NEAR(results_[0].actual, 1.3, 1e-12);
  expect.states[0].stat = "max";
  EXPECT_FALSE(Only(expect).ok);  // 1.4 is above the band
  expect.states[0].stat = "final";
  expect.states[0].to = kInf;
  expect.states[0].min = 1.99;
  expect.states[0].max = 2.01;
  EXPECT_TRUE(Only(expect).ok);
}

TEST_F(ExpectationsTest, EmptyWindowOrUnknownColumnFails) {
  ExpectSpec expect;
  StateExpectationSpec e;
  e.variable = "u";
  e.from = 50;
  expect.states = {e};
  EXPECT_FALSE(Only(expect).ok);
  expect.states[0].variable = "nope";
  expect.states[0].from = 0;
  EXPECT_FALSE(Only(expect).ok);
}

TEST_F(ExpectationsTest, CollisionsGoalAndTracking) {
  ExpectSpec expect;
  expect.collisions = 0;
  metrics_.collisions = 1;
  EXPECT_FALSE(Only(expect).ok);
  metrics_.collisions = 0;
  EXPECT_TRUE(Only(expect).ok);

  expect = {};
  expect.goal_reached = true;
  EXPECT_FALSE(Only(expect).ok);  // no goal figure at all
  metrics_.goal_reached = true;
  EXPECT_TRUE(Only(expect).ok);

  expect = {};
  expect.max_tracking_error_m = 0.5;
  metrics_.tracking_error_mean_m = 0.6;
  EXPECT_FALSE(Only(expect).ok);
}

TEST_F(ExpectationsTest, AnIncompleteRunNeverPasses) {
  metrics_.completed = false;
  const auto results = EvaluateExpectations(ExpectSpec{}, metrics_, trajectory_);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].name, "completed");
  EXPECT_FALSE(results[0].ok);
}

}  // namespace
}  // namespace auvsim
