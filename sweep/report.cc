#include "sweep/report.h"

#include <cmath>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "engine/record/atomic_file.h"
#include "engine/record/run_record.h"
#include "engine/record/run_schema.h"
#include "engine/spec/load_world.h"
#include "engine/spec/scalar_parse.h"
#include "engine/world/world.h"
#include "render/html_page.h"
#include "render/plots.h"
#include "sweep/results.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

// More distinct values than this make a swept key continuous: its success plot bins them.
constexpr size_t kMaxCategories = 12;
constexpr int kRateBins = 8;

std::optional<double> AsNumber(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string Percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * fraction);
  return text;
}

std::string Fixed(double value, int digits = 3) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

// Success rate against override column `k`: per distinct value, or per bin of a numeric key.
std::optional<RateSeries> SuccessAgainst(const ResultTable& table, size_t k) {
  std::map<std::string, std::pair<long, long>> by_value;  // value -> (succeeded, done)
  std::vector<std::string> order;
  bool numeric = true;
  for (const ResultRow& row : table.rows) {
    if (row.state != RunState::kSucceeded && row.state != RunState::kFailed) continue;
    const std::string& v = row.overrides[k];
    if (!by_value.count(v)) order.push_back(v);
    auto& [succeeded, done] = by_value[v];
    succeeded += row.state == RunState::kSucceeded;
    ++done;
    numeric = numeric && AsNumber(v).has_value();
  }
  if (by_value.size() < 2) return std::nullopt;  // not swept, or nothing done
  RateSeries series;
  auto add = [&](double x, long succeeded, long done) {
    const auto [lo, hi] = Wilson95(succeeded, done);
    series.x.push_back(x);
    series.rate.push_back(static_cast<double>(succeeded) / done);
    series.lower.push_back(lo);
    series.upper.push_back(hi);
  };
  if (!numeric) {
    if (by_value.size() > kMaxCategories) return std::nullopt;
    for (const std::string& v : order) {
      series.tick_labels.push_back(v);
      add(static_cast<double>(series.tick_labels.size() - 1), by_value[v].first,
          by_value[v].second);
    }
    return series;
  }
  std::vector<std::pair<double, std::pair<long, long>>> points;
  for (const auto& [v, counts] : by_value) points.push_back({*AsNumber(v), counts});
  std::sort(points.begin(), points.end());
  if (points.size() <= kMaxCategories) {
    for (const auto& [x, counts] : points) add(x, counts.first, counts.second);
    return series;
  }
  const double lo = points.front().first, hi = points.back().first;
  const double width = (hi - lo) / kRateBins;
  std::vector<std::pair<long, long>> bins(kRateBins, {0, 0});
  for (const auto& [x, counts] : points) {
    const size_t b = std::min<size_t>(kRateBins - 1, static_cast<size_t>((x - lo) / width));
    bins[b].first += counts.first;
    bins[b].second += counts.second;
  }
  for (int b = 0; b < kRateBins; ++b) {
    if (bins[b].second > 0) add(lo + (b + 0.5) * width, bins[b].first, bins[b].second);
  }
  return series;
}

std::string SafeStem(const std::string& key) {
  std::string stem;
  for (char c : key) stem += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return stem;
}

std::vector<std::pair<std::string, HtmlCell>> SummaryRows(const SweepSummary& s) {
  std::vector<std::pair<std::string, HtmlCell>> rows;
  rows.push_back({"runs", HtmlCell::Number(std::to_string(s.runs))});
  rows.push_back({"done", HtmlCell::Number(std::to_string(s.done))});
  if (s.pending > 0) {
    rows.push_back(
        {"not done (pending, running or incomplete)", HtmlCell::Fail(std::to_string(s.pending))});
  }
  if (s.success_wilson95) {
    const double rate = static_cast<double>(s.succeeded) / s.done;
    rows.push_back(
        {"success rate (Wilson 95 %)",
         HtmlCell(Percent(rate) + " [" + Percent(s.success_wilson95->first) + ", " +
                      Percent(s.success_wilson95->second) + "]  (" + std::to_string(s.succeeded) +
                      " of " + std::to_string(s.done) + ")",
                  s.failed == 0 ? HtmlCell::Tone::kPass : HtmlCell::Tone::kPlain)});
  }
  rows.push_back(
      {"runs with collisions",
       HtmlCell(std::to_string(s.runs_with_collisions) + " (" + std::to_string(s.collisions) +
                    " contact events)",
                s.runs_with_collisions ? HtmlCell::Tone::kFail : HtmlCell::Tone::kPlain)});
  return rows;
}

std::vector<std::vector<HtmlCell>> QuantileRows(const SweepSummary& s) {
  std::vector<std::vector<HtmlCell>> rows;
  for (const auto& [name, q] : s.quantiles) {
    rows.push_back({name, HtmlCell::Number(std::to_string(q.n)), HtmlCell::Number(Fixed(q.min)),
                    HtmlCell::Number(Fixed(q.p05)), HtmlCell::Number(Fixed(q.median)),
                    HtmlCell::Number(Fixed(q.p95)), HtmlCell::Number(Fixed(q.max))});
  }
  return rows;
}

}  // namespace

ReportFiles WriteSweepReport(const SweepDir& dir, const ReportOptions& options) {
  const ResultTable table = CollectResults(dir);
  // An unknown --by column throws here, before anything is written.
  const SweepSummaries summaries = SummarizeSweep(table, options.by);
  const SweepSummary& summary = summaries.all;
  ReportFiles files;
  files.rows = table.rows.size();
  files.results = dir.root / "results.csv";
  files.summary = dir.root / "summary.json";
  files.page = dir.root / "report.html";
  WriteFileAtomically(files.results, ResultsToCsv(table));
  WriteFileAtomically(files.summary, SummaryToJson(summaries));

  // Plots. A figure that cannot be drawn is a warning: the tables are the result.
  const fs::path plots = dir.root / "plots";
  std::vector<std::pair<fs::path, std::string>> figures;  // png, caption
  auto draw = [&](const std::string& what, const std::function<std::vector<fs::path>()>& f,
                  const std::string& caption) {
    try {
      const std::vector<fs::path> written = f();
      files.plots.insert(files.plots.end(), written.begin(), written.end());
      for (const fs::path& p : written) {
        if (p.extension() == ".png") figures.push_back({p.lexically_relative(dir.root), caption});
      }
    } catch (const std::exception& e) {
      files.warnings.push_back(what + ": " + e.what());
    }
  };
  if (options.plots) {
    for (size_t k = 0; k < table.override_keys.size(); ++k) {
      if (const auto series = SuccessAgainst(table, k)) {
        const std::string& key = table.override_keys[k];
        draw(
            "success vs " + key,
            [&] {
              return WriteRatePlot(plots / ("success_vs_" + SafeStem(key)), "success vs " + key,
                                   key, *series);
            },
            "Success rate against " + key + " with Wilson 95 % intervals");
      }
    }
    std::vector<double> clearance;
    std::map<std::string, std::vector<double>> solve;
    for (const ResultRow& row : table.rows) {
      if (const auto it = row.numbers.find("min_clearance_m"); it != row.numbers.end()) {
        clearance.push_back(it->second);
      }
      for (const auto& [column, value] : row.numbers) {
        if (column.ends_with(".solve_ms.median") || column.ends_with(".solve_ms.max")) {
          solve[column].push_back(value);
        }
      }
    }
    if (!clearance.empty()) {
      draw(
          "clearance histogram",
          [&] {
            return WriteHistogramPlot(plots / "clearance_histogram", "minimum clearance per run",
                                      "min clearance (m)", clearance, 20);
          },
          "Minimum hull clearance of each run (negative: contact)");
    }
    if (!solve.empty()) {
      draw(
          "solve-time CDF",
          [&] {
            return WriteCdfPlot(plots / "solve_time_cdf", "solve time per run", "solve time (ms)",
                                {solve.begin(), solve.end()});
          },
          "Distribution over runs of each run's median and maximum solve time");
    }
    // Paths of done runs, evenly spread when there are more than the overlay holds.
    std::vector<size_t> done;
    for (size_t i = 0; i < table.rows.size(); ++i) {
      if (table.rows[i].state == RunState::kSucceeded || table.rows[i].state == RunState::kFailed) {
        done.push_back(i);
      }
    }
    const size_t shown = std::min(done.size(), options.max_overlay_paths);
    if (shown > 0) {
      std::vector<RunRecord> records;
      std::vector<World> worlds;  // the first run's, compiled so meshes draw by their triangles
      std::vector<bool> succeeded;
      try {
        for (size_t j = 0; j < shown; ++j) {
          const ResultRow& row = table.rows[done[j * done.size() / shown]];
          records.push_back(ReadRunRecord(dir.RunDir(row.id)));
          succeeded.push_back(row.state == RunState::kSucceeded);
          if (worlds.empty()) {
            worlds.push_back(
                CompileWorld(LoadWorldFile(dir.RunDir(row.id) / run_schema::kResolvedWorldFile)));
          }
        }
        std::vector<PlotRun> runs;
        for (const RunRecord& r : records) runs.push_back({"", &r, &worlds.front()});
        draw(
            "path overlay",
            [&] {
              return WritePathOverlayPlot(plots / "paths_top_view",
                                          "top view: " + std::to_string(shown) + " of " +
                                              std::to_string(done.size()) + " done runs",
                                          runs, succeeded);
            },
            "Paths in the x-y plane (blue succeeded, red failed), over the obstacles of run " +
                table.rows[done.front()].id);
      } catch (const std::exception& e) {
        files.warnings.push_back(std::string("path overlay: ") + e.what());
      }
    }
  }

  HtmlPage page("Sweep " + dir.root.filename().string(),
                dir.sweep_file.filename().string() + " over " + dir.world.filename().string() +
                    ", " + std::to_string(table.rows.size()) + " runs");
  page.Section("Summary");
  page.KeyValues(SummaryRows(summary));
  page.Paragraph(
      "A run succeeds when it finished without a fault or collision, reached its goal (if it "
      "has one) and met every expectation of its world.",
      HtmlCell::Tone::kMuted);
  const std::vector<std::string> quantile_header = {"figure", "n",   "min", "p05",
                                                    "median", "p95", "max"};
  if (!summary.quantiles.empty()) {
    page.Section("Figures over runs");
    page.Table(quantile_header, QuantileRows(summary));
  }
  if (!summary.failures.empty()) {
    page.Section("Failures by reason");
    std::vector<std::vector<HtmlCell>> rows;
    for (const auto& [reason, n] : summary.failures) {
      rows.push_back({HtmlCell::Fail(reason), HtmlCell::Number(std::to_string(n))});
    }
    page.Table({"reason", "runs"}, rows);
  }
  if (options.by) {
    page.Section("By " + *options.by);
    std::vector<std::vector<HtmlCell>> rows;
    for (const auto& [value, g] : summaries.groups) {
      std::string rate = "-";
      if (g.success_wilson95) {
        rate = Percent(static_cast<double>(g.succeeded) / g.done) + " [" +
               Percent(g.success_wilson95->first) + ", " + Percent(g.success_wilson95->second) +
               "]";
      }
      auto median = [&](const char* name) -> HtmlCell {
        const auto it = g.quantiles.find(name);
        return HtmlCell::Number(it == g.quantiles.end() ? "-" : Fixed(it->second.median));
      };
      rows.push_back({value, HtmlCell::Number(std::to_string(g.done)), rate,
                      HtmlCell::Number(std::to_string(g.runs_with_collisions)),
                      median("min_clearance_m"), median("time_to_goal_s"),
                      median("tracking_error_mean_m")});
    }
    page.Table({*options.by, "done", "success (Wilson 95 %)", "collided", "clearance median (m)",
                "time to goal median (s)", "tracking error median (m)"},
               rows);
  }
  if (!figures.empty()) {
    page.Section("Plots");
    for (const auto& [png, caption] : figures) page.Figure(png, caption);
  }
  page.Section("Files");
  page.Link("results.csv", "results.csv: one row per run");
  page.Link("summary.json", "summary.json");
  page.Link("manifest.csv", "manifest.csv: the runs and their overrides");
  page.Section("Runs");
  for (const ResultRow& row : table.rows) {
    std::string text = row.id + ": " + RunStateName(row.state);
    if (!row.reason.empty()) text += " (" + row.reason + ")";
    page.Link(fs::path("runs") / row.id, text);
  }
  page.Write(files.page);
  return files;
}

}  // namespace auvsim
