#pragma once
// report.html of a run folder: the world (name, what it holds), the outcome and every
// expectation with pass/fail, every figure of metrics.json, the video, every plot and run.log,
// in one offline page (render/html_page.h) that refers to the folder's own files. Written by
// `auvsim run` after rendering, by `auvsim render RUNDIR` and by `auvsim report RUNDIR`.

#include <filesystem>
#include <stdexcept>

#include "engine/world/world.h"

namespace auvsim {

// A run folder the report cannot be made from (metrics.json missing or malformed); the
// message names the file and, for a parse error, the byte where it failed.
class ReportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes run_dir/report.html atomically and returns its path. Shows what exists in the folder
// (video.mp4, plots/*.png, run.log) and says so when something is missing. Throws ReportError.
std::filesystem::path WriteRunReport(const std::filesystem::path& run_dir, const World& world);

}  // namespace auvsim
