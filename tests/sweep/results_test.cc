// What makes a run done, succeeded or failed, read from its metrics.json.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sweep/sweep_dir.h"

namespace auvsim {
namespace {

// metrics.json text as the run folder reader parses it (a truncated file is "discarded").
bool MarkDone(const std::string& text, std::string* reason) {
  return MetricsMarkDone(nlohmann::ordered_json::parse(text, nullptr, /*allow_exceptions=*/false),
                         reason);
}

TEST(MetricsMarkDone, ClassifiesFinishedRuns) {
  std::string reason;
  EXPECT_TRUE(MarkDone(R"({"stop_reason": "goal", "collisions": 0, "goal_reached": true,
                                  "expectations": {"collisions": {"ok": true}}})",
                       &reason));
  EXPECT_EQ(reason, "");
  EXPECT_TRUE(MarkDone(R"({"stop_reason": "fault", "fault": {"t": 0.1, "what": "NaN"}})", &reason));
  EXPECT_EQ(reason, "fault: NaN");
  EXPECT_TRUE(MarkDone(R"({"stop_reason": "duration", "collisions": 2})", &reason));
  EXPECT_EQ(reason, "collision");
  EXPECT_TRUE(MarkDone(R"({"stop_reason": "duration", "goal_reached": false})", &reason));
  EXPECT_EQ(reason, "goal not reached");
  EXPECT_TRUE(MarkDone(
      R"({"stop_reason": "duration", "expectations": {"a": {"ok": true}, "b": {"ok": false}}})",
      &reason));
  EXPECT_EQ(reason, "expectation: b");
}

TEST(MetricsMarkDone, InterruptedOrTruncatedRunsAreNotDone) {
  std::string reason;
  EXPECT_FALSE(MarkDone(R"({"stop_reason": "interrupted"})", &reason));
  EXPECT_FALSE(MarkDone(R"({"stop_reason": "dur)", &reason));
  EXPECT_FALSE(MarkDone("", &reason));
  EXPECT_FALSE(MarkDone("[1, 2]", &reason));
}

}  // namespace
}  // namespace auvsim
