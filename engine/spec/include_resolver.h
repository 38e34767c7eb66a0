#pragma once
// The top-level `include:` key: a path or a list of paths, each relative to the folder of the
// file that names it. Included files are loaded (recursively), deep-merged in order, and the
// including file is merged on top (MergeInto: maps merge key by key, everything else is
// replaced). A file may be included more than once, but never from within itself (cycle).

#include <filesystem>
#include <string>
#include <vector>

#include "engine/spec/config_tree.h"

namespace auvsim {

// Reads a file into a string, or throws SpecError at `where` naming `key_path`.
std::string ReadTextFile(const std::filesystem::path& file, const SourceLocation& where,
                         const std::string& key_path, const std::string& what);

// Resolves the includes of `root` (the parsed text of `file`, whose relative includes resolve
// against `dir`). On return `root` holds the merged tree; its `include` entry, if any, is the
// list of paths as written, so the reader records them in WorldSpec::include.
void ResolveIncludes(ConfigNode* root, const std::filesystem::path& file,
                     const std::filesystem::path& dir);

}  // namespace auvsim
