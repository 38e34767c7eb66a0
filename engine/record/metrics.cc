#include "engine/record/metrics.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace auvsim {
namespace {

using Json = nlohmann::ordered_json;

Json Number(double value) { return std::isfinite(value) ? Json(value) : Json(nullptr); }

template <class T>
Json Optional(const std::optional<T>& value) {
  if (!value) return nullptr;
  if constexpr (std::is_floating_point_v<T>) return Number(*value);
  return *value;
}

Json EventToJson(const ClearanceEvent& e) {
  return Json{{"t", e.t},
              {"obstacle", e.obstacle},
              {"x", e.position.x()},
              {"y", e.position.y()},
              {"z", e.position.z()}};
}

// "solve_ms.median" nests as {"solve_ms": {"median": ...}}.
void SetDotted(Json* object, const std::string& key, double value) {
  const size_t dot = key.find('.');
  if (dot == std::string::npos) {
    (*object)[key] = Number(value);
    return;
  }
  SetDotted(&(*object)[key.substr(0, dot)], key.substr(dot + 1), value);
}

}  // namespace

bool RunMetrics::AllExpectationsHold() const {
  for (const ExpectationResult& e : expectations) {
    if (!e.ok) return false;
  }
  return true;
}

std::string MetricsToJson(const RunMetrics& m) {
  Json j;
  j["world"] = m.world;
  j["controller"] = m.controller;
  j["seed"] = m.seed;
  j["completed"] = m.completed;
  j["stop_reason"] = m.stop_reason;
  j["sim_time_s"] = m.sim_time_s;
  j["steps"] = m.steps;
  j["control_steps"] = m.control_steps;
  j["wall_time_s"] = m.wall_time_s;
  j["real_time_factor"] = m.real_time_factor();
  j["collisions"] = m.collisions;
  j["min_clearance_m"] = Optional(m.min_clearance_m);
  if (m.min_clearance_m) j["min_clearance"] = EventToJson(m.min_clearance_at);
  j["clearance_checks"] = m.clearance_checks;
  Json events = Json::array();
  for (const ClearanceEvent& e : m.collision_events) events.push_back(EventToJson(e));
  j["collision_events"] = events;
  j["goal_reached"] = Optional(m.goal_reached);
  j["time_to_goal_s"] = Optional(m.time_to_goal_s);
  j["final_goal_distance_m"] = Optional(m.final_goal_distance_m);
  j["tracking_error_m"] = Json{{"mean", Optional(m.tracking_error_mean_m)},
                               {"max", Optional(m.tracking_error_max_m)},
                               {"window_start_s", m.tracking_window_start_s}};
  for (const auto& [group, values] : m.controller_metrics) {
    Json g = Json::object();
    for (const auto& [key, value] : values) SetDotted(&g, key, value);
    j[group] = g;
  }
  if (m.fault_time_s) j["fault"] = Json{{"t", *m.fault_time_s}, {"what", m.fault}};
  if (!m.abort_reason.empty()) j["aborted"] = Json{{"t", m.sim_time_s}, {"reason", m.abort_reason}};
  Json expectations = Json::object();
  for (const ExpectationResult& e : m.expectations) {
    expectations[e.name] =
        Json{{"expected", e.expected}, {"actual", Number(e.actual)}, {"ok", e.ok}};
  }
  j["expectations"] = expectations;
  return j.dump(2) + "\n";
}

namespace {

void VisitScalars(const Json& object, const std::string& prefix,
                  const std::function<void(const std::string& key, const Json& value)>& visit) {
  for (const auto& [key, value] : object.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) {
      VisitScalars(value, name, visit);
    } else if (!value.is_array()) {
      visit(name, value);
    }
  }
}

}  // namespace

void ForEachMetricScalar(
    const Json& metrics,
    const std::function<void(const std::string& key, const Json& value)>& visit) {
  VisitScalars(metrics, "", visit);
}

}  // namespace auvsim
