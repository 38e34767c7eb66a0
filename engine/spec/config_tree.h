#pragma once
// A small YAML-like tree (null, scalar, list, map) whose every node remembers where it was
// written. Includes and --set overrides are merged at this level, so after merging each value
// still points at the file, line and column the user typed it in.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/spec/load_world.h"

namespace auvsim {

struct ConfigEntry;

struct ConfigNode {
  enum class Kind { kNull, kScalar, kList, kMap };

  Kind kind = Kind::kNull;
  SourceLocation location;
  // kScalar: the text as written (quotes removed). `quoted` marks scalars written in quotes or
  // tagged !!str, which are strings and never numbers or booleans.
  std::string text;
  bool quoted = false;
  std::vector<ConfigNode> items;     // kList
  std::vector<ConfigEntry> entries;  // kMap, in file order

  bool IsNull() const { return kind == Kind::kNull; }
  bool IsScalar() const { return kind == Kind::kScalar; }
  bool IsList() const { return kind == Kind::kList; }
  bool IsMap() const { return kind == Kind::kMap; }

  // kMap only: the entry for `key`, or nullptr.
  const ConfigEntry* Find(std::string_view key) const;
  ConfigEntry* Find(std::string_view key);
};

struct ConfigEntry {
  std::string key;
  SourceLocation key_location;
  ConfigNode value;
};

// Deep merge of `top` onto `base`: maps merge key by key (recursively), anything else (lists,
// scalars, null, or a change of kind) is replaced by `top`'s value.
void MergeInto(ConfigNode* base, ConfigNode top);

// "file:line:col" (line and column omitted when unknown).
std::string FormatLocation(const SourceLocation& where);

}  // namespace auvsim
