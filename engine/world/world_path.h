#pragma once
// The one rule for files a world names (meshes, GP models): an absolute path is taken as given;
// a relative one is looked up beside the world file first, then from the current directory.

#include <filesystem>
#include <string>

namespace auvsim {

// The absolute, normalised path of the first place where `file` exists. Throws
// std::runtime_error naming every place it looked when it exists nowhere.
std::filesystem::path ResolveWorldRelativePath(const std::string& file,
                                               const std::filesystem::path& world_file);

}  // namespace auvsim
