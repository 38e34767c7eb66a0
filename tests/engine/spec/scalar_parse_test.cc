// Scalar conversion rules and shortest round-trip formatting.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "engine/spec/scalar_parse.h"

namespace auvsim {
namespace {

ConfigNode Plain(const std::string& text) {
  ConfigNode n;
  n.kind = ConfigNode::Kind::kScalar;
  n.text = text;
  return n;
}

TEST(ScalarParse, Doubles) {
  double v = 0;
  EXPECT_EQ(ParseDouble(Plain("-2.5e-3"), false, &v), "");
  EXPECT_EQ(v, -2.5e-3);
  EXPECT_EQ(ParseDouble(Plain("+7"), false, &v), "");
  EXPECT_EQ(v, 7.0);
  EXPECT_EQ(ParseDouble(Plain("-.inf"), true, &v), "");
  EXPECT_EQ(v, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(ParseDouble(Plain("-.inf"), false, &v), "expected a finite number, got -.inf");
  EXPECT_EQ(ParseDouble(Plain("-.nan"), true, &v), "expected a number, got '-.nan'");
  EXPECT_EQ(ParseDouble(Plain("1.5x"), false, &v), "expected a number, got '1.5x'");
  EXPECT_EQ(ParseDouble(Plain("nan"), true, &v), "expected a number, got 'nan'");
  EXPECT_EQ(ParseDouble(Plain("0x10"), false, &v), "expected a number, got '0x10'");
  EXPECT_EQ(ParseDouble(Plain(""), false, &v), "expected a number, got ''");
  EXPECT_EQ(ParseDouble(Plain("-1e400"), true, &v), "");
  EXPECT_EQ(v, -std::numeric_limits<double>::infinity());
  ConfigNode list;
  list.kind = ConfigNode::Kind::kList;
  list.items.resize(2);
  EXPECT_EQ(ParseDouble(list, false, &v), "expected a number, got a list of 2");
}

TEST(ScalarParse, Integers) {
  std::int64_t v = 0;
  EXPECT_EQ(ParseInteger(Plain("+42"), 0, 100, &v), "");
  EXPECT_EQ(v, 42);
  EXPECT_EQ(ParseInteger(Plain("1e3"), 0, 10000, &v), "expected an integer, got 1e3");
  EXPECT_EQ(ParseInteger(Plain("101"), 0, 100, &v), "expected an integer in [0, 100], got 101");
  EXPECT_EQ(ParseInteger(Plain("99999999999999999999"), 0, 100, &v),
            "expected an integer in [0, 100], got 99999999999999999999");
  EXPECT_EQ(ParseInteger(Plain("+"), 0, 100, &v), "expected an integer, got '+'");
}

TEST(ScalarParse, Booleans) {
  bool b = false;
  EXPECT_EQ(ParseBool(Plain("True"), &b), "");
  EXPECT_TRUE(b);
  EXPECT_EQ(ParseBool(Plain("FALSE"), &b), "");
  EXPECT_FALSE(b);
  EXPECT_EQ(ParseBool(Plain("1"), &b), "expected true or false, got 1");
  ConfigNode quoted = Plain("true");
  quoted.quoted = true;
  EXPECT_EQ(ParseBool(quoted, &b), "expected true or false, got \"true\"");
}

TEST(ScalarParse, FormatDoubleRoundTripsRandomBitPatterns) {
  std::mt19937_64 rng(12345);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t bits = rng();
    double value;
    std::memcpy(&value, &bits, sizeof(value));
    if (std::isnan(value)) continue;
    double back = 0;
    ASSERT_EQ(ParseDouble(Plain(FormatDouble(value)), true, &back), "") << FormatDouble(value);
    std::uint64_t back_bits;
    std::memcpy(&back_bits, &back, sizeof(back));
    ASSERT_EQ(back_bits, bits) << FormatDouble(value);
    ++checked;
  }
  EXPECT_GT(checked, 19000);
  EXPECT_EQ(FormatDouble(0.1), "0.1");
  EXPECT_EQ(FormatDouble(-std::numeric_limits<double>::infinity()), "-.inf");
}

}  // namespace
}  // namespace auvsim
