#pragma once
// The results of a sweep folder: one row per manifest run with its state, failure reason,
// overrides and every scalar of its metrics.json (nested objects flattened with '.', e.g.
// "tracking_error_m.mean", "mpc.solve_ms.median"; lists such as collision_events left out).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sweep/statistics.h"
#include "sweep/sweep_dir.h"

namespace auvsim {

struct ResultRow {
  std::string id;
  RunState state = RunState::kPending;
  std::string reason;
  std::vector<std::string> overrides;          // aligned with Manifest::keys
  std::map<std::string, std::string> metrics;  // column -> cell text ("" for null)
  std::map<std::string, double> numbers;       // the numeric and boolean (0/1) metrics
};

struct ResultTable {
  std::vector<std::string> override_keys;
  std::vector<std::string> metric_columns;  // first-seen order over the runs
  std::vector<ResultRow> rows;
};

ResultTable CollectResults(const SweepDir& dir);
// results.csv text: run, status, reason, override columns, metric columns.
std::string ResultsToCsv(const ResultTable& table);

// The summary of a set of rows (the whole sweep or one --by group).
struct SweepSummary {
  long runs = 0, done = 0, pending = 0, succeeded = 0, failed = 0;
  std::optional<std::pair<double, double>> success_wilson95;  // over done runs
  long runs_with_collisions = 0;
  long collisions = 0;
  std::map<std::string, Quantiles> quantiles;  // min_clearance_m, time_to_goal_s, ...
  std::map<std::string, long> failures;        // by reason
};
SweepSummary Summarize(const ResultTable& table, const std::vector<size_t>& rows);

// The summary of the whole sweep and, with `by`, one per value of that column (override or
// metric) in the order the values first appear: summary.json and report.html both show them.
struct SweepSummaries {
  SweepSummary all;
  std::optional<std::string> by;
  std::vector<std::pair<std::string, SweepSummary>> groups;
};
// Throws std::invalid_argument for an unknown `by` (GroupRows).
SweepSummaries SummarizeSweep(const ResultTable& table, const std::optional<std::string>& by);

// summary.json text.
std::string SummaryToJson(const SweepSummaries& summaries);

// The row indices of each value of column `by` (an override key or a metric column), in the
// order the values first appear. Throws std::invalid_argument naming the columns when unknown.
std::vector<std::pair<std::string, std::vector<size_t>>> GroupRows(const ResultTable& table,
                                                                   const std::string& by);

}  // namespace auvsim
