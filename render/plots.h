#pragma once
// Figures of a run in the style of the paper (Liu et al. 2024), drawn with PLplot's cairo
// devices as PNG and SVG:
//   path_3d      3-D path with the obstacles (wireframes), start, goal, seabed and reference,
//                at equal scale on all three axes (Fig. 3, 8, 11)
//   top_view     path in the x-y plane; each obstacle's footprint outline (dashed) and its cut
//                at the depth the path has where it passes closest (filled), or how far the
//                path passes above or below it; the minimum-clearance point (Fig. 7, 9)
//   depth_profile  depth vs distance along the path with the obstacles' vertical extents where
//                the path passes over or under them (3-D worlds only)
//   clearance    hull clearance vs time with contact, the MPC safety margin, the expected
//                minimum and the minimum reached (worlds with obstacles or a seabed)
//   mpc_solves   solve wall time (against the control period) and iterations per control
//                step, failed solves and GP-MPC's nominal fallbacks marked (runs with solves.csv)
//   states       u, v, w, r, q, psi, theta, z vs time with the MPC's state bounds (Fig. 8, 10, 12)
//   inputs       actuator inputs vs time with the actuation limits
//   tracking_error  |p - p_ref| and per-axis errors vs time, when a reference exists (Fig. 4, 6)
// The path figures also draw the route planner's routes (route.csv) when the run has one.
// Comparison plots overlay several runs (paths and states).

#include <filesystem>
#include <string>
#include <vector>

#include "engine/record/run_record.h"
#include "engine/world/world.h"

namespace auvsim {

struct PlotRun {
  std::string label;
  const RunRecord* record = nullptr;
  const World* world = nullptr;  // the spec and the loaded meshes
};

// Writes into `out_dir` (created) and returns the files. Throws std::runtime_error on failure.
std::vector<std::filesystem::path> WriteRunPlots(const RunRecord& record, const World& world,
                                                 const std::filesystem::path& out_dir);
// compare_top_view, compare_states and (when every run has a reference) compare_tracking_error.
std::vector<std::filesystem::path> WriteComparisonPlots(const std::vector<PlotRun>& runs,
                                                        const std::filesystem::path& out_dir);

// `auvsim plot RUNDIR...`: reads each run directory (trajectory.csv and world.resolved.yaml,
// compiled so mesh obstacles are drawn by their triangles),
// labels it by its directory name (made unique), writes its plots into out_dir/<label>/ and,
// for two or more runs, the comparison plots into out_dir.
std::vector<std::filesystem::path> PlotRuns(const std::vector<std::filesystem::path>& run_dirs,
                                            const std::filesystem::path& out_dir);

// Figures of a sweep (`auvsim sweep report`).
// A rate with its interval per x: numeric x, or categories (tick_labels, x = 0, 1, ...).
struct RateSeries {
  std::vector<double> x, rate, lower, upper;
  std::vector<std::string> tick_labels;
};
std::vector<std::filesystem::path> WriteRatePlot(const std::filesystem::path& stem,
                                                 const std::string& title,
                                                 const std::string& x_label,
                                                 const RateSeries& series);
std::vector<std::filesystem::path> WriteHistogramPlot(const std::filesystem::path& stem,
                                                      const std::string& title,
                                                      const std::string& x_label,
                                                      const std::vector<double>& values, int bins);
// Empirical CDFs, one line per labelled sample.
std::vector<std::filesystem::path> WriteCdfPlot(
    const std::filesystem::path& stem, const std::string& title, const std::string& x_label,
    const std::vector<std::pair<std::string, std::vector<double>>>& samples);
// Every run's path in the x-y plane (blue: succeeded, red: failed) over the first run's
// obstacles and goal.
std::vector<std::filesystem::path> WritePathOverlayPlot(const std::filesystem::path& stem,
                                                        const std::string& title,
                                                        const std::vector<PlotRun>& runs,
                                                        const std::vector<bool>& succeeded);

}  // namespace auvsim
