#pragma once
// Per-field checks attached to Visit() calls in the spec structs' Serialize methods.
// The reading archive applies them while it still knows the field's file:line:col, so each
// error names the key path, what was expected and what was found. Every double is also
// required to be finite unless AllowInfinite is given.

#include <initializer_list>
#include <string_view>
#include <vector>

namespace auvsim::check {

// value > 0 (element-wise for vectors).
struct Positive {};
// value >= 0 (element-wise for vectors).
struct NonNegative {};
// lo <= value <= hi (element-wise for vectors).
struct InRange {
  double lo;
  double hi;
};
// Accepts +-inf (written `.inf` / `-.inf` in YAML) in addition to finite numbers.
struct AllowInfinite {};
// String must be one of the listed words.
struct OneOf {
  std::vector<std::string_view> words;
  OneOf(std::initializer_list<std::string_view> w) : words(w) {}
};
// Dynamic-size vector must have exactly n elements.
struct Size {
  int n;
};
// Dynamic-size vector (or list) must not be empty.
struct NonEmpty {};

}  // namespace auvsim::check
