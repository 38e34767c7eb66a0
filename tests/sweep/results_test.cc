// What makes a run done, succeeded or failed, read from its metrics.json.

#include <gtest/gtest.h>

#include "sweep/sweep_dir.h"

namespace auvsim {
namespace {

TEST(MetricsMarkDone, ClassifiesFinishedRuns) {
  std::string reason;
  EXPECT_TRUE(MetricsMarkDone(R"({"stop_reason": "goal", "collisions": 0, "goal_reached": true,
                                  "expectations": {"collisions": {"ok": true}}})",
                              &reason));
  EXPECT_EQ(reason, "");
  EXPECT_TRUE(
      MetricsMarkDone(R"({"stop_reason": "fault", "fault": {"t": 0.1, "what": "NaN"}})", &reason));
  EXPECT_EQ(reason, "fault: NaN");
  EXPECT_TRUE(MetricsMarkDone(R"({"stop_reason": "duration", "collisions": 2})", &reason));
  EXPECT_EQ(reason, "collision");
  EXPECT_TRUE(MetricsMarkDone(R"({"stop_reason": "duration", "goal_reached": false})", &reason));
  EXPECT_EQ(reason, "goal not reached");
  EXPECT_TRUE(MetricsMarkDone(
      R"({"stop_reason": "duration", "expectations": {"a": {"ok": true}, "b": {"ok": false}}})",
      &reason));
  EXPECT_EQ(reason, "expectation: b");
}

TEST(MetricsMarkDone, InterruptedOrTruncatedRunsAreNotDone) {
  std::string reason;
  EXPECT_FALSE(MetricsMarkDone(R"({"stop_reason": "interrupted"})", &reason));
  EXPECT_FALSE(MetricsMarkDone(R"({"stop_reason": "dur)", &reason));
  EXPECT_FALSE(MetricsMarkDone("", &reason));
  EXPECT_FALSE(MetricsMarkDone("[1, 2]", &reason));
}

}  // namespace
}  // namespace auvsim
