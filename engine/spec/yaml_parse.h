#pragma once
// YAML text -> ConfigNode, with 1-based source locations taken from yaml-cpp's marks.
// Anchors and aliases resolve within one text; `<<` merge keys (which yaml-cpp 0.7 leaves as an
// ordinary key) are applied here: keys written in the map win over merged ones, and among
// several merged maps the earlier one wins (YAML merge-key rules). Duplicate keys are errors.

#include <string>
#include <string_view>

#include "engine/spec/config_tree.h"

namespace auvsim {

struct YamlOrigin {
  std::string file;       // shown in locations
  int line_offset = 0;    // added to yaml-cpp's 0-based line
  int column_offset = 0;  // added to yaml-cpp's 0-based column (for --set values)
};

// Parses exactly one document. An empty text (or one holding only comments) yields a null node
// located at the start of the file. Throws SpecError.
ConfigNode ParseYaml(std::string_view text, const YamlOrigin& origin);

}  // namespace auvsim
