// ForEachMetricScalar reads back what MetricsToJson nests: dotted keys in file order, lists out.

#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/record/metrics.h"

namespace auvsim {
namespace {

using ::testing::Contains;
using ::testing::Not;
using ::testing::Pair;

std::vector<std::pair<std::string, std::string>> Scalars(const RunMetrics& m) {
  std::vector<std::pair<std::string, std::string>> out;
  ForEachMetricScalar(nlohmann::ordered_json::parse(MetricsToJson(m)),
                      [&](const std::string& key, const nlohmann::ordered_json& value) {
                        out.push_back({key, value.dump()});
                      });
  return out;
}

TEST(ForEachMetricScalar, VisitsNestedScalarsByDottedKeyAndLeavesListsOut) {
  RunMetrics m;
  m.stop_reason = "goal";
  m.collisions = 1;
  m.collision_events.push_back({1.5, 0, Vec3(1, 2, 3)});
  m.tracking_error_mean_m = 0.25;
  m.controller_metrics["mpc"]["solve_ms.median"] = 3.5;
  m.expectations.push_back({"collisions", "== 0", 1.0, false});
  const auto scalars = Scalars(m);

  EXPECT_THAT(scalars, Contains(Pair("stop_reason", "\"goal\"")));
  EXPECT_THAT(scalars, Contains(Pair("tracking_error_m.mean", "0.25")));
  EXPECT_THAT(scalars, Contains(Pair("tracking_error_m.max", "null")));
  EXPECT_THAT(scalars, Contains(Pair("mpc.solve_ms.median", "3.5")));
  EXPECT_THAT(scalars, Contains(Pair("expectations.collisions.ok", "false")));
  for (const auto& [key, value] : scalars)
    EXPECT_THAT(key, Not(::testing::StartsWith("collision_events")));
  // File order: what MetricsToJson writes first comes first.
  ASSERT_FALSE(scalars.empty());
  EXPECT_EQ(scalars.front().first, "world");
}

}  // namespace
}  // namespace auvsim
