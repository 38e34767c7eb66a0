// Every input the fuzzer ever found crashing, hanging or leaking (tests/fuzz/corpus/) must now
// be rejected with a located SpecError or load cleanly.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

TEST(FuzzRegressions, KeptCrashersLoadOrFailWithLocation) {
  const fs::path corpus = fs::path(AUVSIM_SOURCE_DIR) / "tests" / "fuzz" / "corpus";
  int inputs = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(corpus)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    ++inputs;
    try {
      LoadWorldString(text.str(), entry.path().filename().string(), {}, "/nonexistent");
    } catch (const SpecError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(entry.path().filename().string() + ":", 0), 0u)
          << e.what();
    }
  }
  EXPECT_GT(inputs, 0);
}

TEST(FuzzRegressions, ControlBytesAndInvalidUtf8AreRejectedWithTheirPosition) {
  try {
    LoadWorldString("name: a\nmission: {duration: 5\x01}\n", "w.yaml");
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_STREQ(e.what(), "w.yaml:2:22: expected UTF-8 text, got byte 0x01");
  }
  try {
    LoadWorldString("name: \xff\n", "w.yaml");
    FAIL();
  } catch (const SpecError& e) {
    EXPECT_STREQ(e.what(), "w.yaml:1:7: expected UTF-8 text, got byte 0xFF");
  }
  // Real UTF-8 is fine.
  EXPECT_EQ(LoadWorldString("name: \"Fahrt \xc3\xbc\"\n", "w.yaml").spec.name, "Fahrt \xc3\xbc");
}

}  // namespace
}  // namespace auvsim
