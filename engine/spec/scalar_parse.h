#pragma once
// Strict conversion of YAML scalars to numbers, booleans and strings. Each function returns an
// empty string on success, or the "expected ..., got ..." text of the error so the caller can
// prefix it with the location and key path.
//
// Accepted spellings (YAML 1.2 core schema, plain scalars only; quoted scalars are strings):
//   numbers   1, -2.5, +3e4, .5, .inf, -.inf, +.inf (.Inf, .INF); never .nan; inf only where
//             the key allows it, and a literal that overflows (1e400) counts as inf
//   integers  decimal digits with an optional sign, within the target type's range
//   booleans  true, false (also True/TRUE/False/FALSE); yes/no/on/off are rejected

#include <cstdint>
#include <string>

#include "engine/spec/config_tree.h"

namespace auvsim {

std::string ParseDouble(const ConfigNode& node, bool allow_infinite, double* out);
std::string ParseInteger(const ConfigNode& node, std::int64_t lo, std::int64_t hi,
                         std::int64_t* out);
std::string ParseBool(const ConfigNode& node, bool* out);
std::string ParseString(const ConfigNode& node, std::string* out);

// Short description of a node for "got ..." in messages: 1.5 (a plain number), 'abc' (other
// plain text), "abc" (quoted text), null, a map, a list of 2.
std::string DescribeNode(const ConfigNode& node);

// True for a plain scalar that reads as a (possibly infinite or NaN) number.
bool LooksNumeric(const ConfigNode& node);

// Shortest text that parses back to exactly `value`; .inf / -.inf / .nan for non-finite values.
std::string FormatDouble(double value);

}  // namespace auvsim
