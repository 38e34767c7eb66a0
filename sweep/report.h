#pragma once
// `auvsim sweep report DIR`: from the run folders, into DIR
//   results.csv    one row per run: state, failure reason, overrides, every scalar metric
//   summary.json   success rate with its Wilson 95 % interval, collisions, quantiles of
//                  clearance, time to goal, tracking error and solve times, failures by reason;
//                  with --by KEY also per value of KEY
//   plots/         success rate against each swept key, clearance histogram, solve-time CDF,
//                  every path in the top view (PNG and SVG)
//   report.html    one offline page with the summary, the plots and links to every run

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep/sweep_dir.h"

namespace auvsim {

struct ReportOptions {
  std::optional<std::string> by;
  bool plots = true;
  // The top-view overlay draws at most this many paths (evenly spread over the manifest).
  size_t max_overlay_paths = 200;
};

struct ReportFiles {
  std::filesystem::path results, summary, page;
  std::vector<std::filesystem::path> plots;
  std::vector<std::string> warnings;  // plots that could not be drawn
  size_t rows = 0;
};

// Throws std::invalid_argument for an unknown --by column (before writing anything).
ReportFiles WriteSweepReport(const SweepDir& dir, const ReportOptions& options);

}  // namespace auvsim
