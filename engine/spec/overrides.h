#pragma once
// Command-line overrides `--set dotted.path=value`, applied to the merged tree after includes.
// The path is keys separated by '.', with list indices in brackets
// (`obstacles[1].ellipsoid.radii`); an index equal to the list length appends (so
// `expect.states[0].variable=u` works on a file without `expect.states`). Missing keys are created
// (the strict read then rejects any the schema does not know). The value is YAML (`3`, `[1, 2, 3]`,
// `{x: 5}`, `true`) and is merged like an included file: maps merge key by key, anything else
// replaces. Locations are "<command line>":1:column, the column counted in the override string.

#include <string>
#include <vector>

#include "engine/spec/config_tree.h"

namespace auvsim {

inline constexpr const char* kCommandLine = "<command line>";

void ApplyOverride(ConfigNode* root, const std::string& override_text);

}  // namespace auvsim
