#include "engine/world/world_path.h"

#include <stdexcept>
#include <vector>

namespace auvsim {

std::filesystem::path ResolveWorldRelativePath(const std::string& file,
                                               const std::filesystem::path& world_file) {
  const std::filesystem::path given(file);
  std::vector<std::filesystem::path> candidates;
  if (given.is_absolute()) {
    candidates.push_back(given);
  } else {
    if (!world_file.empty()) candidates.push_back(world_file.parent_path() / given);
    candidates.push_back(given);
  }
  std::string looked;
  for (const std::filesystem::path& candidate : candidates) {
    const std::filesystem::path path = std::filesystem::absolute(candidate).lexically_normal();
    std::error_code error;
    if (std::filesystem::is_regular_file(path, error)) return path;
    looked += (looked.empty() ? "" : ", ") + path.string();
  }
  throw std::runtime_error("'" + file + "' not found (looked at " + looked + ")");
}

}  // namespace auvsim
