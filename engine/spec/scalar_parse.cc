#include "engine/spec/scalar_parse.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string_view>
#include <system_error>

namespace auvsim {
namespace {

enum class NumberKind { kNotANumber, kFinite, kInfinite, kOverflow, kNaN };

struct Number {
  NumberKind kind = NumberKind::kNotANumber;
  double value = 0.0;
};

bool IsOneOf(std::string_view s, std::initializer_list<std::string_view> words) {
  for (std::string_view w : words) {
    if (s == w) return true;
  }
  return false;
}

// Splits an optional leading sign; returns -1 or +1.
int TakeSign(std::string_view* s) {
  if (!s->empty() && ((*s)[0] == '+' || (*s)[0] == '-')) {
    const int sign = (*s)[0] == '-' ? -1 : 1;
    s->remove_prefix(1);
    return sign;
  }
  return 1;
}

Number ClassifyNumber(std::string_view text) {
  std::string_view body = text;
  const int sign = TakeSign(&body);
  if (IsOneOf(body, {".inf", ".Inf", ".INF"})) {
    return {NumberKind::kInfinite, sign * std::numeric_limits<double>::infinity()};
  }
  if (IsOneOf(body, {".nan", ".NaN", ".NAN"}) && body.size() == text.size()) {
    return {NumberKind::kNaN, std::numeric_limits<double>::quiet_NaN()};
  }
  // from_chars also accepts "inf" and "nan"; YAML spells those .inf and .nan, so require a
  // digit or a decimal point up front.
  if (body.empty() || !(std::isdigit(static_cast<unsigned char>(body[0])) || body[0] == '.')) {
    return {};
  }
  double magnitude = 0.0;
  const char* end = body.data() + body.size();
  auto [ptr, ec] = std::from_chars(body.data(), end, magnitude, std::chars_format::general);
  if (ptr != end) return {};
  if (ec == std::errc::result_out_of_range) {
    // Overflow (1e400) or underflow (1e-400): strtod tells which and rounds underflow properly.
    const double v = std::strtod(std::string(body).c_str(), nullptr);
    if (std::isinf(v)) return {NumberKind::kOverflow, sign * v};
    return {NumberKind::kFinite, sign * v};
  }
  if (ec != std::errc()) return {};
  return {NumberKind::kFinite, sign * magnitude};
}

}  // namespace

std::string DescribeNode(const ConfigNode& node) {
  switch (node.kind) {
    case ConfigNode::Kind::kNull:
      return "null";
    case ConfigNode::Kind::kMap:
      return "a map";
    case ConfigNode::Kind::kList:
      return "a list of " + std::to_string(node.items.size());
    case ConfigNode::Kind::kScalar:
      break;
  }
  constexpr size_t kMaxShown = 60;
  const std::string shown =
      node.text.size() > kMaxShown ? node.text.substr(0, kMaxShown) + "..." : node.text;
  if (node.quoted) return "\"" + shown + "\"";
  if (LooksNumeric(node)) return shown;
  return "'" + shown + "'";
}

bool LooksNumeric(const ConfigNode& node) {
  return node.IsScalar() && !node.quoted &&
         ClassifyNumber(node.text).kind != NumberKind::kNotANumber;
}

std::string ParseDouble(const ConfigNode& node, bool allow_infinite, double* out) {
  if (!node.IsScalar() || node.quoted) return "expected a number, got " + DescribeNode(node);
  const Number n = ClassifyNumber(node.text);
  switch (n.kind) {
    case NumberKind::kNotANumber:
      if (IsOneOf(node.text, {"inf", "-inf", "+inf", "infinity", "-infinity"})) {
        return "expected a number, got '" + node.text + "' (YAML writes infinity as .inf or -.inf)";
      }
      return "expected a number, got " + DescribeNode(node);
    case NumberKind::kNaN:
      return "expected a number, got " + node.text + " (NaN is never allowed)";
    case NumberKind::kOverflow:
      if (!allow_infinite) {
        return "expected a finite number, got " + node.text + " (overflows to infinity)";
      }
      break;
    case NumberKind::kInfinite:
      if (!allow_infinite) return "expected a finite number, got " + node.text;
      break;
    case NumberKind::kFinite:
      break;
  }
  *out = n.value;
  return {};
}

std::string ParseInteger(const ConfigNode& node, std::int64_t lo, std::int64_t hi,
                         std::int64_t* out) {
  if (!node.IsScalar() || node.quoted) return "expected an integer, got " + DescribeNode(node);
  std::string_view body = node.text;
  if (!body.empty() && body[0] == '+') body.remove_prefix(1);
  std::int64_t value = 0;
  const char* end = body.data() + body.size();
  auto [ptr, ec] = std::from_chars(body.data(), end, value);
  std::string range = "[";  // appended piecewise to dodge a GCC 12 -Wrestrict false positive
  range += std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (ptr != end || body.empty() || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    return "expected an integer, got " + DescribeNode(node);
  }
  if (ec == std::errc::result_out_of_range || value < lo || value > hi) {
    return "expected an integer in " + range + ", got " + node.text;
  }
  *out = value;
  return {};
}

std::string ParseBool(const ConfigNode& node, bool* out) {
  if (node.IsScalar() && !node.quoted) {
    if (IsOneOf(node.text, {"true", "True", "TRUE"})) {
      *out = true;
      return {};
    }
    if (IsOneOf(node.text, {"false", "False", "FALSE"})) {
      *out = false;
      return {};
    }
    if (IsOneOf(node.text, {"yes", "Yes", "YES", "no", "No", "NO", "on", "On", "ON", "off", "Off",
                            "OFF", "y", "n"})) {
      return "expected true or false, got '" + node.text + "' (YAML 1.2 booleans are true/false)";
    }
  }
  return "expected true or false, got " + DescribeNode(node);
}

std::string ParseString(const ConfigNode& node, std::string* out) {
  if (!node.IsScalar()) return "expected a string, got " + DescribeNode(node);
  *out = node.text;
  return {};
}

std::string FormatDouble(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[64];
  auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  (void)ec;  // 64 bytes always hold the shortest representation of a double
  return std::string(buffer, ptr);
}

}  // namespace auvsim
