#pragma once
// Whole files read into memory: the small JSON and CSV files of run and sweep folders.

#include <filesystem>
#include <optional>
#include <string>

namespace auvsim {

// The bytes of `file`, or nullopt when it cannot be opened (absent, no permission).
std::optional<std::string> ReadFileText(const std::filesystem::path& file);

}  // namespace auvsim
