#include "engine/spec/config_tree.h"
#include "engine/spec/load_world.h"

namespace auvsim {
namespace {

// "a.b[2].c" -> "a.b[2]" -> "a.b" -> "a" -> "".
std::string ParentPath(const std::string& path) {
  const size_t cut = path.find_last_of(".[");
  return cut == std::string::npos ? std::string() : path.substr(0, cut);
}

}  // namespace

void SourceMap::Set(const std::string& path, SourceLocation location) {
  if (path.empty()) root_file_ = location.file;
  locations_[path] = std::move(location);
}

SourceLocation SourceMap::Find(const std::string& path) const {
  std::string probe = path;
  while (true) {
    if (auto it = locations_.find(probe); it != locations_.end()) return it->second;
    if (probe.empty()) break;
    probe = ParentPath(probe);
  }
  return {root_file_, 0, 0};
}

}  // namespace auvsim
