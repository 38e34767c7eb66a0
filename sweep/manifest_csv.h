#pragma once
// manifest.csv: one row per run, `run` then one column per override key, each cell the value's
// YAML text. Cells are quoted RFC 4180 style when they hold a comma, quote or line break, so any
// key or value round-trips as data.

#include <filesystem>
#include <string>

#include "sweep/expansion.h"

namespace auvsim {

std::string ManifestToCsv(const Manifest& manifest);
// Throws std::runtime_error naming file:line on a malformed manifest.
Manifest ManifestFromCsv(const std::string& text, const std::string& display_name);
Manifest ReadManifest(const std::filesystem::path& file);

// CSV cell quoting shared with results.csv.
void AppendCsvCell(std::string* out, const std::string& cell);
// Splits CSV text into rows of cells; throws std::runtime_error at file:line when malformed.
std::vector<std::vector<std::string>> ParseCsvRows(const std::string& text,
                                                   const std::string& display_name);

}  // namespace auvsim
