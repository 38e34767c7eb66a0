// manifest.csv round trips any key and value, and malformed files name their line.

#include "sweep/manifest_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace auvsim {
namespace {

TEST(ManifestCsv, RoundTripsCommasQuotesAndLineBreaks) {
  Manifest m;
  m.keys = {"a", "b,c", "name"};
  m.runs.push_back({"0000", {"1", "'x, y'", "\"$(touch p); echo \"\"hi\"\"\""}});
  m.runs.push_back({"0001", {"[1, 2]", "", "line\nbreak"}});
  const std::string csv = ManifestToCsv(m);
  const Manifest back = ManifestFromCsv(csv, "m.csv");
  EXPECT_EQ(back.keys, m.keys);
  ASSERT_EQ(back.runs.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.runs[i].id, m.runs[i].id);
    EXPECT_EQ(back.runs[i].values, m.runs[i].values);
  }
}

TEST(ManifestCsv, RejectsMalformedFiles) {
  EXPECT_THROW(ManifestFromCsv("id,a\n0,1\n", "m.csv"), std::runtime_error);
  EXPECT_THROW(ManifestFromCsv("run,a\n0000,1,2\n", "m.csv"), std::runtime_error);
  try {
    ManifestFromCsv("run,a\n0000,\"open\n", "m.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("m.csv:2: unterminated"));
  }
}

}  // namespace
}  // namespace auvsim
