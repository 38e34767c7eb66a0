#include "engine/spec/config_tree.h"

#include <algorithm>

namespace auvsim {

const ConfigEntry* ConfigNode::Find(std::string_view key) const {
  auto it = std::find_if(entries.begin(), entries.end(),
                         [&](const ConfigEntry& e) { return e.key == key; });
  return it == entries.end() ? nullptr : &*it;
}

ConfigEntry* ConfigNode::Find(std::string_view key) {
  auto it = std::find_if(entries.begin(), entries.end(),
                         [&](const ConfigEntry& e) { return e.key == key; });
  return it == entries.end() ? nullptr : &*it;
}

void MergeInto(ConfigNode* base, ConfigNode top) {
  if (!base->IsMap() || !top.IsMap()) {
    *base = std::move(top);
    return;
  }
  for (ConfigEntry& entry : top.entries) {
    if (ConfigEntry* existing = base->Find(entry.key)) {
      existing->key_location = entry.key_location;
      MergeInto(&existing->value, std::move(entry.value));
    } else {
      base->entries.push_back(std::move(entry));
    }
  }
  base->location = top.location;
}

std::string FormatLocation(const SourceLocation& where) {
  std::string out = where.file;
  if (where.line > 0) {
    // Appended piecewise: `":" + std::string` trips a GCC 12 -Wrestrict false positive.
    out += ':';
    out += std::to_string(where.line);
    if (where.column > 0) {
      out += ':';
      out += std::to_string(where.column);
    }
  }
  return out;
}

}  // namespace auvsim
