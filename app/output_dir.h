#pragma once
// The run directory: created if needed, proven writable before any simulation starts, and
// cleared of a previous run's files so nothing stale is mixed with the new results.

#include <filesystem>

namespace auvsim {

// Throws std::runtime_error with the path and the system's reason when the folder cannot be
// created or written (read-only, disk full, a file in the way).
void PrepareOutputDirectory(const std::filesystem::path& dir);

}  // namespace auvsim
