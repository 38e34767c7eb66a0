#include "sweep/results.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "engine/record/metrics.h"
#include "engine/spec/scalar_parse.h"
#include "sweep/manifest_csv.h"

namespace auvsim {
namespace {

using Json = nlohmann::ordered_json;

// The figures summarised as quantiles: metric column -> summary name.
const std::vector<std::pair<std::string, std::string>> kQuantileMetrics = {
    {"min_clearance_m", "min_clearance_m"},
    {"time_to_goal_s", "time_to_goal_s"},
    {"final_goal_distance_m", "final_goal_distance_m"},
    {"tracking_error_m.mean", "tracking_error_mean_m"},
    {"tracking_error_m.max", "tracking_error_max_m"},
    {"wall_time_s", "wall_time_s"},
};

// The metric cells of `row` from its metrics.json; new columns are appended to `columns`.
void AddMetrics(const Json& metrics, ResultRow* row, std::vector<std::string>* columns,
                std::set<std::string>* known) {
  ForEachMetricScalar(metrics, [&](const std::string& name, const Json& value) {
    std::string cell;
    if (value.is_boolean()) {
      cell = value.get<bool>() ? "true" : "false";
      row->numbers[name] = value.get<bool>() ? 1.0 : 0.0;
    } else if (value.is_number_integer() || value.is_number_unsigned()) {
      cell = value.dump();
      row->numbers[name] = value.get<double>();
    } else if (value.is_number()) {
      cell = FormatDouble(value.get<double>());
      row->numbers[name] = value.get<double>();
    } else if (value.is_string()) {
      cell = value.get<std::string>();
    }
    row->metrics[name] = cell;
    if (known->insert(name).second) columns->push_back(name);
  });
}

Json QuantilesJson(const Quantiles& q) {
  return Json{{"n", q.n},     {"min", q.min}, {"p05", q.p05}, {"p25", q.p25},  {"median", q.median},
              {"p75", q.p75}, {"p95", q.p95}, {"max", q.max}, {"mean", q.mean}};
}

Json SummaryJson(const SweepSummary& s) {
  Json j;
  j["runs"] = s.runs;
  j["done"] = s.done;
  j["pending"] = s.pending;
  j["succeeded"] = s.succeeded;
  j["failed"] = s.failed;
  if (s.success_wilson95) {
    j["success_rate"] = Json{{"value", static_cast<double>(s.succeeded) / s.done},
                             {"wilson95", {s.success_wilson95->first, s.success_wilson95->second}}};
  } else {
    j["success_rate"] = nullptr;
  }
  j["collisions"] = Json{{"runs_with_collisions", s.runs_with_collisions}, {"total", s.collisions}};
  Json quantiles = Json::object();
  for (const auto& [name, q] : s.quantiles) quantiles[name] = QuantilesJson(q);
  j["quantiles"] = quantiles;
  Json failures = Json::object();
  for (const auto& [reason, n] : s.failures) failures[reason] = n;
  j["failures"] = failures;
  return j;
}

}  // namespace

ResultTable CollectResults(const SweepDir& dir) {
  ResultTable table;
  table.override_keys = dir.manifest.keys;
  std::set<std::string> known;
  table.rows.reserve(dir.manifest.runs.size());
  for (const Manifest::Run& run : dir.manifest.runs) {
    ResultRow row;
    row.id = run.id;
    row.overrides = run.values;
    Json metrics;  // set for done runs only, and then an object
    const RunStatus status = ReadRunStatus(dir, run.id, &metrics);
    row.state = status.state;
    row.reason = status.reason;
    if (metrics.is_object()) AddMetrics(metrics, &row, &table.metric_columns, &known);
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string ResultsToCsv(const ResultTable& table) {
  std::string out = "run,status,reason";
  for (const auto* columns : {&table.override_keys, &table.metric_columns}) {
    for (const std::string& c : *columns) {
      out.push_back(',');
      AppendCsvCell(&out, c);
    }
  }
  out.push_back('\n');
  for (const ResultRow& row : table.rows) {
    out += row.id;
    out += ',';
    out += RunStateName(row.state);
    out += ',';
    AppendCsvCell(&out, row.reason);
    for (const std::string& v : row.overrides) {
      out.push_back(',');
      AppendCsvCell(&out, v);
    }
    for (const std::string& c : table.metric_columns) {
      out.push_back(',');
      const auto it = row.metrics.find(c);
      if (it != row.metrics.end()) AppendCsvCell(&out, it->second);
    }
    out.push_back('\n');
  }
  return out;
}

SweepSummary Summarize(const ResultTable& table, const std::vector<size_t>& rows) {
  SweepSummary s;
  std::map<std::string, std::vector<double>> samples;
  // Solve times come from whichever controller group reports them (mpc, gp_mpc, ...).
  std::vector<std::string> solve_columns;
  for (const std::string& c : table.metric_columns) {
    for (const char* suffix : {".solve_ms.median", ".solve_ms.p95", ".solve_ms.max"}) {
      if (c.ends_with(suffix)) solve_columns.push_back(c);
    }
  }
  for (size_t index : rows) {
    const ResultRow& row = table.rows[index];
    ++s.runs;
    if (row.state == RunState::kPending || row.state == RunState::kRunning) {
      ++s.pending;
      continue;
    }
    ++s.done;
    if (row.state == RunState::kSucceeded) {
      ++s.succeeded;
    } else {
      ++s.failed;
      ++s.failures[row.reason];
    }
    if (const auto it = row.numbers.find("collisions"); it != row.numbers.end()) {
      s.collisions += static_cast<long>(it->second);
      if (it->second > 0) ++s.runs_with_collisions;
    }
    for (const auto& [column, name] : kQuantileMetrics) {
      if (const auto it = row.numbers.find(column); it != row.numbers.end()) {
        samples[name].push_back(it->second);
      }
    }
    for (const std::string& column : solve_columns) {
      if (const auto it = row.numbers.find(column); it != row.numbers.end()) {
        samples[column].push_back(it->second);
      }
    }
  }
  if (s.done > 0) s.success_wilson95 = Wilson95(s.succeeded, s.done);
  for (auto& [name, values] : samples) {
    if (auto q = ComputeQuantiles(std::move(values))) s.quantiles[name] = *q;
  }
  return s;
}

std::vector<std::pair<std::string, std::vector<size_t>>> GroupRows(const ResultTable& table,
                                                                   const std::string& by) {
  std::optional<size_t> override_index;
  for (size_t k = 0; k < table.override_keys.size(); ++k) {
    if (table.override_keys[k] == by) override_index = k;
  }
  bool metric = false;
  for (const std::string& c : table.metric_columns) metric = metric || c == by;
  if (!override_index && !metric) {
    std::string columns;
    for (const auto* list : {&table.override_keys, &table.metric_columns}) {
      for (const std::string& c : *list) columns += (columns.empty() ? "" : ", ") + c;
    }
    throw std::invalid_argument("--by: no column '" + by + "' in the results (columns: " + columns +
                                ")");
  }
  std::vector<std::pair<std::string, std::vector<size_t>>> groups;
  std::map<std::string, size_t> position;
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const ResultRow& row = table.rows[i];
    std::string value;
    if (override_index) {
      value = row.overrides[*override_index];
    } else if (const auto it = row.metrics.find(by); it != row.metrics.end()) {
      value = it->second;
    }
    const auto [it, fresh] = position.emplace(value, groups.size());
    if (fresh) groups.push_back({value, {}});
    groups[it->second].second.push_back(i);
  }
  return groups;
}

SweepSummaries SummarizeSweep(const ResultTable& table, const std::optional<std::string>& by) {
  SweepSummaries s;
  s.by = by;
  if (by) {
    for (const auto& [value, rows] : GroupRows(table, *by)) {
      s.groups.push_back({value, Summarize(table, rows)});
    }
  }
  std::vector<size_t> all(table.rows.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  s.all = Summarize(table, all);
  return s;
}

std::string SummaryToJson(const SweepSummaries& summaries) {
  Json j = SummaryJson(summaries.all);
  if (summaries.by) {
    Json groups = Json::array();
    for (const auto& [value, summary] : summaries.groups) {
      Json g = SummaryJson(summary);
      g["value"] = value;
      groups.push_back(g);
    }
    j["by"] = Json{{"key", *summaries.by}, {"groups", groups}};
  }
  return j.dump(2) + "\n";
}

}  // namespace auvsim
