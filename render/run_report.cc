#include "render/run_report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "engine/record/file_text.h"
#include "engine/record/metrics.h"
#include "engine/record/run_schema.h"
#include "render/html_page.h"

namespace auvsim {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// What each plot of render/plots.cc shows, in reading order; other PNGs of plots/ follow by name.
const std::vector<std::pair<std::string, std::string>> kPlotCaptions = {
    {"path_3d", "3-D path with the obstacles, start and goal (equal scale)"},
    {"top_view", "Top view; obstacles shaded by their depth relative to the path"},
    {"depth_profile", "Depth along the path with the obstacles' vertical extents"},
    {"clearance", "Hull clearance vs time with the safety margin and the minimum"},
    {"mpc_solves", "MPC solve time and iterations per control step"},
    {"states", "States vs time (red dashed: MPC bounds)"},
    {"inputs", "Actuator inputs vs time (red dashed: actuation limits)"},
    {"tracking_error", "Tracking error vs time"},
};

// A run.log longer than this is shown by its tail (the file itself stays linked).
constexpr size_t kMaxLogBytes = 200 * 1024;

std::string FormatNumber(double value) {
  if (!std::isfinite(value)) return std::isnan(value) ? "n/a" : (value > 0 ? "inf" : "-inf");
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

std::string FormatValue(const Json& value) {
  if (value.is_null()) return "n/a";
  if (value.is_boolean()) return value.get<bool>() ? "yes" : "no";
  if (value.is_number()) return FormatNumber(value.get<double>());
  if (value.is_string()) return value.get<std::string>();
  return value.dump();
}

// Every scalar of metrics.json with its dotted key ("mpc.solve_ms.median"); the expectations
// and event lists have their own sections.
std::vector<std::pair<std::string, HtmlCell>> MetricRows(const Json& metrics) {
  std::vector<std::pair<std::string, HtmlCell>> rows;
  ForEachMetricScalar(metrics, [&rows](const std::string& key, const Json& value) {
    if (key.starts_with("expectations.")) return;
    rows.push_back({key, value.is_number() ? HtmlCell::Number(FormatValue(value))
                                           : HtmlCell(FormatValue(value))});
  });
  return rows;
}

Json ReadMetrics(const fs::path& file) {
  const std::optional<std::string> text = ReadFileText(file);
  if (!text) throw ReportError(file.string() + ": missing (not a finished run folder?)");
  try {
    Json metrics = Json::parse(*text);
    if (!metrics.is_object()) {
      throw ReportError(file.string() + ": expected a JSON object, found " +
                        std::string(metrics.type_name()));
    }
    return metrics;
  } catch (const Json::parse_error& e) {
    throw ReportError(file.string() + ": byte " + std::to_string(e.byte) + ": " + e.what());
  }
}

const char* ObstacleKind(const ObstacleSpec& obstacle) {
  return std::visit([](const auto& o) { return std::decay_t<decltype(o)>::kKey; }, obstacle);
}

// One line saying what the world holds, derived from the resolved spec.
std::string DescribeWorld(const WorldSpec& spec) {
  std::map<std::string, int> kinds;
  for (const ObstacleSpec& obstacle : spec.obstacles) ++kinds[ObstacleKind(obstacle)];
  std::string text = "REMUS 100, controller " + spec.controller.kind + ", " +
                     FormatNumber(spec.mission.duration) + " s";
  if (spec.obstacles.empty()) {
    text += ", no obstacles";
  } else {
    text.append(", ").append(std::to_string(spec.obstacles.size())).append(" obstacle(s):");
    for (const auto& [kind, count] : kinds) {
      text.append(" ").append(std::to_string(count)).append(" ").append(kind);
    }
  }
  if (std::isfinite(spec.environment.seabed_depth)) {
    text += ", seabed at " + FormatNumber(spec.environment.seabed_depth) + " m";
  }
  if (spec.mission.reference.kind != "none") {
    text += ", tracks a " + spec.mission.reference.kind + " reference";
  }
  if (spec.mission.goal) {
    const Vec3& g = spec.mission.goal->position;
    text += ", goal at (" + FormatNumber(g.x()) + ", " + FormatNumber(g.y()) + ", " +
            FormatNumber(g.z()) + ") m";
  }
  return text;
}

void OutcomeSection(const Json& metrics, HtmlPage* page) {
  page->Section("Outcome");
  const auto get = [&metrics](const char* key) {
    return metrics.contains(key) ? metrics[key] : Json();
  };
  const bool faulted = metrics.contains("fault");
  const Json expectations = get("expectations");
  bool all_hold = true;
  if (expectations.is_object()) {
    for (const auto& e : expectations) all_hold &= e.value("ok", false);
  }
  std::vector<std::pair<std::string, HtmlCell>> rows;
  const std::string stop = FormatValue(get("stop_reason"));
  rows.push_back({"stopped by", faulted ? HtmlCell::Fail(stop) : HtmlCell(stop)});
  if (faulted) {
    rows.push_back(
        {"fault", HtmlCell::Fail("t = " + FormatValue(metrics["fault"].value("t", Json())) +
                                 " s: " + FormatValue(metrics["fault"].value("what", Json())))});
  }
  if (const Json goal = get("goal_reached"); !goal.is_null()) {
    rows.push_back(
        {"goal", goal.get<bool>() ? HtmlCell::Pass("reached") : HtmlCell::Fail("not reached")});
  }
  if (const Json collisions = get("collisions"); collisions.is_number()) {
    const int n = collisions.get<int>();
    rows.push_back(
        {"collisions", n == 0 ? HtmlCell::Pass("0") : HtmlCell::Fail(std::to_string(n))});
  }
  if (const Json clearance = get("min_clearance_m"); clearance.is_number()) {
    std::string where = FormatValue(clearance) + " m";
    if (metrics.contains("min_clearance")) {
      where += " at t = " + FormatValue(metrics["min_clearance"].value("t", Json())) + " s";
    }
    rows.push_back({"minimum clearance", where});
  }
  if (expectations.is_object() && !expectations.empty()) {
    rows.push_back(
        {"expectations", all_hold ? HtmlCell::Pass("all hold") : HtmlCell::Fail("some failed")});
  }
  page->KeyValues(rows);
  if (expectations.is_object() && !expectations.empty()) {
    std::vector<std::vector<HtmlCell>> table;
    for (auto it = expectations.begin(); it != expectations.end(); ++it) {
      const bool ok = it->value("ok", false);
      table.push_back({it.key(), FormatValue(it->value("expected", Json())),
                       HtmlCell::Number(FormatValue(it->value("actual", Json()))),
                       ok ? HtmlCell::Pass("pass") : HtmlCell::Fail("FAIL")});
    }
    page->Table({"expectation", "expected", "actual", "result"}, table);
  } else {
    page->Paragraph("The world sets no expectations.", HtmlCell::Tone::kMuted);
  }
}

std::vector<fs::path> PlotImages(const fs::path& run_dir) {
  std::vector<fs::path> found;
  if (fs::is_directory(run_dir / "plots")) {
    for (const auto& entry : fs::directory_iterator(run_dir / "plots")) {
      if (entry.path().extension() == ".png") found.push_back(entry.path().filename());
    }
  }
  const auto rank = [](const fs::path& name) {
    const std::string stem = name.stem().string();
    for (size_t i = 0; i < kPlotCaptions.size(); ++i) {
      if (kPlotCaptions[i].first == stem) return i;
    }
    return kPlotCaptions.size();
  };
  std::sort(found.begin(), found.end(), [&rank](const fs::path& a, const fs::path& b) {
    return std::pair(rank(a), a) < std::pair(rank(b), b);
  });
  return found;
}

std::string PlotCaption(const fs::path& name) {
  for (const auto& [stem, caption] : kPlotCaptions) {
    if (stem == name.stem().string()) return caption;
  }
  return name.stem().string();
}

}  // namespace

fs::path WriteRunReport(const fs::path& run_dir, const World& world) {
  const Json metrics = ReadMetrics(run_dir / run_schema::kMetricsFile);
  const WorldSpec& spec = world.spec;
  const std::string name = spec.name.empty() ? run_dir.filename().string() : spec.name;
  HtmlPage page(name, DescribeWorld(spec));

  OutcomeSection(metrics, &page);

  page.Section("Video");
  if (fs::exists(run_dir / "video.mp4")) {
    page.Video("video.mp4", "Chase camera (" + spec.render.camera + "), " +
                                std::to_string(spec.render.width) + "x" +
                                std::to_string(spec.render.height) + " at " +
                                FormatNumber(spec.render.fps) + " fps");
  } else if (fs::exists(run_dir / "frames" / "frame_00000.png")) {
    page.Paragraph("No video in this folder (ffmpeg missing or video off); the first frame:",
                   HtmlCell::Tone::kMuted);
    page.Figure("frames/frame_00000.png", "frame 0");
  } else {
    page.Paragraph("No video or frames in this folder (rendering off or not run).",
                   HtmlCell::Tone::kMuted);
  }

  page.Section("Plots");
  const std::vector<fs::path> plots = PlotImages(run_dir);
  if (plots.empty()) page.Paragraph("No plots in this folder.", HtmlCell::Tone::kMuted);
  for (const fs::path& plot : plots) page.Figure(fs::path("plots") / plot, PlotCaption(plot));

  page.Section("Metrics");
  page.KeyValues(MetricRows(metrics));
  page.Link(run_schema::kMetricsFile, "metrics.json");
  page.Link(run_schema::kResolvedWorldFile, "world.resolved.yaml (the world as run)");

  page.Section("Run log");
  const fs::path log_file = run_dir / run_schema::kLogFile;
  if (fs::exists(log_file)) {
    std::string log = ReadFileText(log_file).value_or("");
    if (log.size() > kMaxLogBytes) {
      page.Paragraph("The last " + std::to_string(kMaxLogBytes / 1024) + " KiB of " +
                         std::to_string(log.size() / 1024) + " KiB:",
                     HtmlCell::Tone::kMuted);
      log = log.substr(log.size() - kMaxLogBytes);
    }
    page.Preformatted(log);
    page.Link(run_schema::kLogFile, "run.log");
  } else {
    page.Paragraph("No run.log in this folder.", HtmlCell::Tone::kMuted);
  }

  const fs::path file = run_dir / "report.html";
  page.Write(file);
  return file;
}

}  // namespace auvsim
