#include "engine/spec/validate.h"
#include "engine/record/run_schema.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "engine/spec/key_suggestion.h"
#include "engine/spec/scalar_parse.h"

namespace auvsim {
namespace {

class Validator {
 public:
  Validator(const WorldSpec& spec, const SourceMap& locations)
      : spec_(spec), locations_(locations) {}

  void Run() {
    CheckActuation();
    CheckMission();
    CheckObstacles();
    CheckController();
    CheckRender();
    CheckExpectations();
  }

 private:
  [[noreturn]] void Fail(const std::string& path, const std::string& message) const {
    throw SpecError(locations_.Find(path), path, message);
  }

  static std::string Index(const std::string& path, Eigen::Index i) {
    return path + "[" + std::to_string(i) + "]";
  }

  static std::string Vector(const Vec3& v) {
    // Appended piecewise: `"[" + std::string` trips a GCC 12 -Wrestrict false positive.
    std::string out = "[";
    out += FormatDouble(v.x()) + ", " + FormatDouble(v.y()) + ", " + FormatDouble(v.z()) + "]";
    return out;
  }

  void CheckLimit(const std::string& path, const LimitSpec& limit) const {
    if (limit.min > limit.max) {
      Fail(path + ".min",
           "expected min <= max (" + FormatDouble(limit.max) + "), got " + FormatDouble(limit.min));
    }
  }

  // Element-wise lo <= hi for bound vectors of equal size.
  void CheckBounds(const std::string& lo_path, const Eigen::VectorXd& lo,
                   const std::string& hi_name, const Eigen::VectorXd& hi) const {
    if (lo.size() != hi.size()) return;  // sizes are checked separately
    for (Eigen::Index i = 0; i < lo.size(); ++i) {
      if (lo[i] > hi[i]) {
        Fail(Index(lo_path, i), "expected a value <= " + hi_name + "[" + std::to_string(i) + "] (" +
                                    FormatDouble(hi[i]) + "), got " + FormatDouble(lo[i]));
      }
    }
  }

  void CheckActuation() const {
    const ActuationSpec& a = spec_.vehicle.actuation;
    CheckLimit("vehicle.actuation.thrust", a.thrust);
    CheckLimit("vehicle.actuation.rudder", a.rudder);
    CheckLimit("vehicle.actuation.stern", a.stern);
    CheckBounds("vehicle.actuation.tau_min", a.tau_min, "tau_max", a.tau_max);
  }

  void CheckMission() const {
    const MissionSpec& m = spec_.mission;
    if (!(m.tracking_window_start < m.duration)) {
      Fail("mission.tracking_window_start", "expected a time before mission.duration (" +
                                                FormatDouble(m.duration) + " s), got " +
                                                FormatDouble(m.tracking_window_start));
    }
    if (m.planner.kind != "none") CheckPlanner();
    if (m.reference.kind == "waypoints" && m.reference.points.size() < 2) {
      Fail("mission.reference.points",
           "expected at least 2 points for a waypoints reference, got " +
               std::to_string(m.reference.points.size()));
    }
  }

  // A route needs a goal to go to, an MPC to follow it and no reference trajectory in its way.
  void CheckPlanner() const {
    const MissionSpec& m = spec_.mission;
    // Appended piecewise: `"'" + std::string` trips the GCC 12 -Wrestrict false positive.
    std::string kind = "'";
    kind += m.planner.kind + "'";
    if (!m.goal) {
      Fail("mission.planner.kind",
           "expected mission.goal to plan a route to with planner " + kind + ", got no goal");
    }
    if (m.reference.kind != "none") {
      Fail("mission.planner.kind", "expected planner 'none' with a mission.reference (" +
                                       m.reference.kind + "), got " + kind);
    }
    const std::string& controller = spec_.controller.kind;
    if (controller != "mpc" && controller != "gp_mpc") {
      Fail("mission.planner.kind",
           "expected controller.kind mpc or gp_mpc to follow the route of " + kind + ", got '" +
               controller + "'");
    }
    if (m.planner.seed == 0) {
      Fail("mission.planner.seed", "expected a seed >= 1 (0 asks OMPL for a random one), got 0");
    }
  }

  // The obstacle (at its initial pose) containing `p`, as "obstacles[i] (ellipsoid ...)", or "".
  std::string ContainingObstacle(const Vec3& p) const {
    for (size_t i = 0; i < spec_.obstacles.size(); ++i) {
      const std::string name = "obstacles[" + std::to_string(i) + "]";
      if (const auto* e = std::get_if<EllipsoidSpec>(&spec_.obstacles[i])) {
        if (((p - e->position).array() / e->radii.array()).matrix().squaredNorm() <= 1.0) {
          return name + " (ellipsoid at " + Vector(e->position) + ", radii " + Vector(e->radii) +
                 ")";
        }
      } else if (const auto* c = std::get_if<CylinderSpec>(&spec_.obstacles[i])) {
        const double dx = (p.x() - c->position.x()) / c->radii.x();
        const double dy = (p.y() - c->position.y()) / c->radii.y();
        if (dx * dx + dy * dy <= 1.0 && std::abs(p.z() - c->position.z()) <= c->height / 2) {
          return name + " (cylinder at " + Vector(c->position) + ")";
        }
      }
    }
    return {};
  }

  void CheckObstacles() const {
    for (size_t i = 0; i < spec_.obstacles.size(); ++i) {
      if (const auto* mesh = std::get_if<MeshSpec>(&spec_.obstacles[i])) {
        if (mesh->file.empty()) {
          Fail("obstacles[" + std::to_string(i) + "].mesh.file",
               "expected the path of a mesh file, got an empty path");
        }
      }
    }
    if (spec_.mission.goal) {
      const Vec3& goal = spec_.mission.goal->position;
      if (std::string inside = ContainingObstacle(goal); !inside.empty()) {
        Fail("mission.goal.position",
             "expected a goal outside every obstacle, got " + Vector(goal) + " inside " + inside);
      }
    }
    const InitialStateSpec& s = spec_.vehicle.initial;
    const Vec3 start(s.x, s.y, s.z);
    if (std::string inside = ContainingObstacle(start); !inside.empty()) {
      Fail("vehicle.initial", "expected a start position outside every obstacle, got " +
                                  Vector(start) + " inside " + inside);
    }
  }

  int InputCount() const { return spec_.vehicle.actuation.kind == "fully_actuated" ? 6 : 3; }

  void CheckSize(const std::string& path, const Eigen::VectorXd& v, int n,
                 const std::string& why) const {
    if (v.size() != n) {
      Fail(path, "expected a list of " + std::to_string(n) + " numbers (one per " + why +
                     "), got a list of " + std::to_string(v.size()));
    }
  }

  void CheckController() const {
    const ControllerSpec& c = spec_.controller;
    const double steps = c.period * spec_.physics.rate;
    if (std::round(steps) < 1 || std::abs(steps - std::round(steps)) > 1e-9 * steps) {
      Fail("controller.period", "expected a whole multiple of 1/physics.rate (" +
                                    FormatDouble(1.0 / spec_.physics.rate) + " s), got " +
                                    FormatDouble(c.period));
    }
    if (c.kind == "open_loop") CheckSchedule();
    if (c.kind == "mpc" || c.kind == "gp_mpc") CheckMpc();
    if (c.kind == "gp_mpc") CheckResidualTraining();
  }

 public:
  // What GP residual training needs (train-gp runs it on any world): the prediction model fits
  // the actuation and the excitation spans at least two control periods.
  void CheckResidualTraining() const {
    const ControllerSpec& c = spec_.controller;
    CheckModelActuation(InfoOf(c.mpc.model));
    if (static_cast<int>(c.gp.excitation_duration / c.period) < 2) {
      Fail("controller.gp.excitation_duration", "expected at least two control periods (" +
                                                    FormatDouble(2 * c.period) + " s), got " +
                                                    FormatDouble(c.gp.excitation_duration));
    }
  }

 private:
  void CheckModelActuation(const PredictionModelInfo& model) const {
    const ActuationSpec& actuation = spec_.vehicle.actuation;
    if (actuation.kind != model.actuation) {
      Fail("controller.mpc.model", "expected a model for " + actuation.kind + " actuation, got '" +
                                       std::string(model.name) + "' (needs " +
                                       std::string(model.actuation) + ")");
    }
  }

  void CheckSchedule() const {
    const std::vector<ScheduleStep>& schedule = spec_.controller.schedule;
    const int inputs = InputCount();
    const std::string why = "input of " + spec_.vehicle.actuation.kind + " actuation";
    for (size_t i = 0; i < schedule.size(); ++i) {
      const std::string step = "controller.schedule[" + std::to_string(i) + "]";
      if (i > 0 && !(schedule[i].t > schedule[i - 1].t)) {
        Fail(step + ".t", "expected a time after the previous step's (" +
                              FormatDouble(schedule[i - 1].t) + " s), got " +
                              FormatDouble(schedule[i].t));
      }
      CheckSize(step + ".inputs", schedule[i].inputs, inputs, why);
    }
  }

  void CheckMpc() const {
    const MpcSpec& mpc = spec_.controller.mpc;
    const PredictionModelInfo& model = InfoOf(mpc.model);
    CheckModelActuation(model);
    const std::string states = "state of the " + std::string(model.name) + " model";
    const std::string inputs = "input of the " + std::string(model.name) + " model";
    const std::string p = "controller.mpc.";
    CheckSize(p + "Q", mpc.Q, model.states(), states);
    CheckSize(p + "R", mpc.R, model.inputs(), inputs);
    CheckSize(p + "S", mpc.S, model.inputs(), inputs);
    // Empty state bounds mean unconstrained; empty input bounds of models whose inputs are
    // actuator commands mean the actuator limits. Accelerations need explicit bounds.
    const bool inputs_required = !model.InputBoundsFromActuators();
    if (inputs_required || mpc.input_min.size() > 0) {
      CheckSize(p + "input_min", mpc.input_min, model.inputs(), inputs);
    }
    if (inputs_required || mpc.input_max.size() > 0) {
      CheckSize(p + "input_max", mpc.input_max, model.inputs(), inputs);
    }
    if (mpc.state_min.size() > 0) CheckSize(p + "state_min", mpc.state_min, model.states(), states);
    if (mpc.state_max.size() > 0) CheckSize(p + "state_max", mpc.state_max, model.states(), states);
    CheckBounds(p + "input_min", mpc.input_min, "input_max", mpc.input_max);
    CheckBounds(p + "state_min", mpc.state_min, "state_max", mpc.state_max);
    if (model.InputBoundsFromActuators()) CheckInputBoundsMeetActuators(model);
  }

  // The MPC's input bounds intersected with the actuator limits (what the controller applies)
  // must leave some input.
  void CheckInputBoundsMeetActuators(const PredictionModelInfo& model) const {
    const MpcSpec& mpc = spec_.controller.mpc;
    const ActuationSpec& a = spec_.vehicle.actuation;
    const LimitSpec* limits[] = {&a.thrust, &a.rudder, &a.stern};
    for (int i = 0; i < model.inputs(); ++i) {
      const double lo =
          mpc.input_min.size() ? std::max(limits[i]->min, mpc.input_min[i]) : limits[i]->min;
      const double hi =
          mpc.input_max.size() ? std::min(limits[i]->max, mpc.input_max[i]) : limits[i]->max;
      if (lo > hi) {
        const bool min_too_high = mpc.input_min.size() && mpc.input_min[i] > limits[i]->max;
        const std::string key = min_too_high ? "input_min" : "input_max";
        Fail(Index("controller.mpc." + key, i),
             "expected bounds overlapping the " + std::string(model.input_names[i]) +
                 " actuator limits [" + FormatDouble(limits[i]->min) + ", " +
                 FormatDouble(limits[i]->max) + "], got [" + FormatDouble(lo) + ", " +
                 FormatDouble(hi) + "] after intersecting");
      }
    }
  }

  void CheckRender() const {
    const RenderSpec& r = spec_.render;
    if (r.width % 2 != 0) {
      Fail("render.width",
           "expected an even width (H.264 yuv420p), got " + std::to_string(r.width));
    }
    if (r.height % 2 != 0) {
      Fail("render.height",
           "expected an even height (H.264 yuv420p), got " + std::to_string(r.height));
    }
  }

  // The columns trajectory.csv will have for this world.
  std::vector<std::string_view> RecordedColumns() const {
    return run_schema::TrajectoryColumns(spec_.vehicle.actuation.kind == "fully_actuated",
                                         spec_.mission.reference.kind != "none");
  }

  void CheckExpectations() const {
    const std::vector<std::string_view> columns = RecordedColumns();
    for (size_t i = 0; i < spec_.expect.states.size(); ++i) {
      const StateExpectationSpec& e = spec_.expect.states[i];
      const std::string path = "expect.states[" + std::to_string(i) + "]";
      bool known = false;
      for (std::string_view c : columns) known = known || c == e.variable;
      if (!known) {
        Fail(path + ".variable", "expected a trajectory column of this world (" +
                                     JoinWords(columns) + "), got '" + e.variable + "'" +
                                     DidYouMean(e.variable, columns));
      }
      if (e.from > e.to) {
        Fail(path + ".from",
             "expected from <= to (" + FormatDouble(e.to) + "), got " + FormatDouble(e.from));
      }
      if (e.min > e.max) {
        Fail(path + ".min",
             "expected min <= max (" + FormatDouble(e.max) + "), got " + FormatDouble(e.min));
      }
    }
  }

  const WorldSpec& spec_;
  const SourceMap& locations_;
};

}  // namespace

void ValidateWorld(const WorldSpec& spec, const SourceMap& locations) {
  Validator(spec, locations).Run();
}

void ValidateResidualTraining(const WorldSpec& spec, const SourceMap& locations) {
  Validator(spec, locations).CheckResidualTraining();
}

}  // namespace auvsim
