#include "engine/run/runner.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include "control/controller.h"
#include "engine/plant/measurement_noise.h"
#include "engine/plant/plant.h"
#include "engine/run/atomic_file.h"
#include "engine/run/clearance_tracker.h"
#include "engine/run/csv_writer.h"
#include "engine/run/expectations.h"
#include "engine/run/run_files.h"
#include "engine/run/saturation_monitor.h"
#include "engine/run/trajectory_recorder.h"
#include "engine/world/obstacle_motion.h"

namespace auvsim {
namespace {

std::vector<std::string> TrajectoryColumns(const World& world) {
  std::vector<std::string> columns = {"t", "x", "y", "z", "phi", "theta", "psi",
                                      "u", "v", "w", "p", "q",   "r"};
  if (world.NumInputs() == 6) {
    columns.insert(columns.end(), {"tau_x", "tau_y", "tau_z", "tau_k", "tau_m", "tau_n"});
  } else {
    columns.insert(columns.end(), {"thrust", "rudder", "stern"});
  }
  columns.push_back("clearance_m");
  if (world.reference.active()) columns.insert(columns.end(), {"ref_x", "ref_y", "ref_z"});
  return columns;
}

bool IsFinite(const VehicleState& s) {
  return s.position.allFinite() && s.euler.allFinite() && s.nu.allFinite();
}

std::string Describe(const VehicleState& s) {
  std::ostringstream out;
  out << "position [" << s.position.transpose() << "], attitude [" << s.euler.transpose()
      << "], velocity [" << s.nu.transpose() << "]";
  return out.str();
}

// Time-stamped lines for run.log.
class RunLog {
 public:
  void Line(double t, const std::string& text) {
    char stamp[32];
    std::snprintf(stamp, sizeof(stamp), "[t=%9.3f] ", t);
    text_.append(stamp).append(text).push_back('\n');
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

// plan.csv, constraints.csv and obstacles.csv.
class ControlOutputs {
 public:
  ControlOutputs(const std::filesystem::path& dir, bool closed_loop, bool moving_obstacles) {
    if (closed_loop) {
      plan_.emplace(dir / run_files::kPlan);
      plan_->Write("t,stage,x,y,z\n");
      constraints_.emplace(dir / run_files::kConstraints);
      constraints_->Write("t,obstacle,shape,cx,cy,cz,ax,ay,az\n");
    }
    if (moving_obstacles) {
      obstacles_.emplace(dir / run_files::kObstacles);
      obstacles_->Write("t,obstacle,cx,cy,cz\n");
    }
  }

  void Control(double t, const ControlResult& result) {
    if (!plan_) return;
    std::string rows;
    for (size_t k = 0; k < result.predicted_positions.size(); ++k) {
      const Vec3& p = result.predicted_positions[k];
      const double row[] = {t, static_cast<double>(k), p.x(), p.y(), p.z()};
      AppendCsvRow(&rows, row, 5);
    }
    plan_->Write(rows);
    rows.clear();
    for (const ActiveConstraint& c : result.constraints) {
      AppendNumber(&rows, t);
      rows.push_back(',');
      rows.append(std::to_string(c.obstacle)).append(c.cylinder ? ",cylinder," : ",ellipsoid,");
      const double row[] = {c.center.x(), c.center.y(), c.center.z(),
                            c.radii.x(),  c.radii.y(),  c.radii.z()};
      AppendCsvRow(&rows, row, 6);
    }
    constraints_->Write(rows);
  }

  void Obstacles(double t, const ObstacleStates& states) {
    if (!obstacles_) return;
    std::string rows;
    for (const ObstacleState& s : states) {
      const double row[] = {t, static_cast<double>(s.id), s.center.x(), s.center.y(), s.center.z()};
      AppendCsvRow(&rows, row, 5);
    }
    obstacles_->Write(rows);
  }

  void Commit() {
    for (auto* file : {&plan_, &constraints_, &obstacles_}) {
      if (*file) (*file)->Commit();
    }
  }

 private:
  std::optional<AtomicFile> plan_, constraints_, obstacles_;
};

class Simulation {
 public:
  Simulation(const World& world, const RunOptions& options)
      : world_(world),
        spec_(world.spec),
        options_(options),
        plant_(spec_.vehicle, spec_.environment, spec_.physics, spec_.noise.seed),
        noise_(spec_.noise.measurement_variance, spec_.noise.seed),
        motion_(spec_),
        clearance_(world),
        trajectory_(TrajectoryColumns(world), options.out_dir / run_files::kTrajectory),
        outputs_(options.out_dir, spec_.controller.kind != "open_loop", motion_.any_motion()),
        progress_(options.progress, spec_.mission.duration),
        saturation_(spec_.vehicle.actuation) {
    metrics_.world = spec_.name;
    metrics_.controller = spec_.controller.kind;
    metrics_.seed = spec_.noise.seed;
    metrics_.tracking_window_start_s = spec_.mission.tracking_window_start;
    row_.resize(trajectory_.columns().size());
  }

  RunResult Run() {
    const auto wall_start = std::chrono::steady_clock::now();
    int exit_code = kExitOk;
    try {
      controller_ = MakeController(world_);
      Loop();
    } catch (const std::exception& e) {
      Fault(plant_.time(), std::string("internal failure: ") + e.what());
    }
    metrics_.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    progress_.Finish(metrics_.sim_time_s);
    Finish();
    if (metrics_.stop_reason == "interrupted") {
      exit_code = kExitInterrupted;
    } else if (metrics_.fault_time_s) {
      exit_code = kExitInternalFailure;
    } else if (!metrics_.AllExpectationsHold()) {
      exit_code = kExitExpectationFailed;
    }
    return {metrics_, exit_code};
  }

 private:
  void Loop() {
    const double h = plant_.substep();
    const int substeps_per_control =
        static_cast<int>(std::lround(spec_.controller.period * spec_.physics.rate));
    output_every_ = std::max(1L, std::lround(spec_.physics.rate / spec_.physics.output_rate));
    const long total_substeps = std::lround(spec_.mission.duration * spec_.physics.rate);
    metrics_.stop_reason = "duration";

    VehicleState state = plant_.State();
    Record(0.0, state);
    while (metrics_.steps < total_substeps) {
      if (options_.stop_requested != nullptr && options_.stop_requested->load()) {
        metrics_.stop_reason = "interrupted";
        log_.Line(plant_.time(), "interrupted: stopping with the files written so far");
        return;
      }
      const double t = plant_.time();
      ControlStep(t, state);
      if (ReachedGoal(t, state)) return;

      const int n =
          static_cast<int>(std::min<long>(substeps_per_control, total_substeps - metrics_.steps));
      bool fault = false;
      plant_.Advance(n, [&] {
        if (fault) return;
        ++metrics_.steps;
        const VehicleState before = state;
        state = plant_.State();
        if (!IsFinite(state)) {
          fault = true;
          return;
        }
        motion_.Advance(h, before);
        clearance_.AfterSubstep(plant_.time(), h, before, state, motion_.states());
        if (metrics_.steps % output_every_ == 0) Record(plant_.time(), state);
      });
      if (fault) {
        Fault(plant_.time(), "non-finite vehicle state: " + Describe(plant_.State()));
        return;
      }
      ++metrics_.control_steps;
      metrics_.sim_time_s = plant_.time();
      progress_.Update(metrics_.sim_time_s);
    }
    metrics_.sim_time_s = plant_.time();
    TrackingSample(metrics_.sim_time_s, state);
    ReachedGoal(metrics_.sim_time_s, state);
  }

  void ControlStep(double t, const VehicleState& state) {
    TrackingSample(t, state);
    ControlRequest request;
    request.t = t;
    request.measured = noise_.Apply(state);
    request.applied = plant_.Actuators();
    saturation_.Observe(t, spec_.controller.period, request.applied);
    request.obstacles = &motion_.states();
    const ControlResult result = controller_->Compute(request);
    for (const std::string& line : controller_->DrainLog()) log_.Line(t, line);
    if (!result.command.allFinite()) {
      throw std::runtime_error("controller returned a non-finite command");
    }
    plant_.SetCommand(result.command);
    outputs_.Control(t, result);
  }

  void TrackingSample(double t, const VehicleState& state) {
    if (!world_.reference.active() || t < spec_.mission.tracking_window_start) return;
    const double error = (state.position - world_.reference.Position(t)).norm();
    tracking_sum_ += error;
    ++tracking_count_;
    metrics_.tracking_error_mean_m = tracking_sum_ / tracking_count_;
    metrics_.tracking_error_max_m = std::max(metrics_.tracking_error_max_m.value_or(0.0), error);
  }

  bool ReachedGoal(double t, const VehicleState& state) {
    if (!spec_.mission.goal) return false;
    const double distance = (state.position - spec_.mission.goal->position).norm();
    metrics_.final_goal_distance_m = distance;
    if (!metrics_.goal_reached.value_or(false)) {
      metrics_.goal_reached = distance <= spec_.mission.goal->tolerance;
      if (*metrics_.goal_reached) {
        metrics_.time_to_goal_s = t;
        log_.Line(t, "goal reached");
      }
    }
    if (*metrics_.goal_reached && spec_.mission.stop_at_goal) {
      metrics_.stop_reason = "goal";
      metrics_.sim_time_s = t;
      return true;
    }
    return false;
  }

  void Record(double t, const VehicleState& s) {
    size_t i = 0;
    row_[i++] = t;
    for (int k = 0; k < 3; ++k) row_[i++] = s.position[k];
    for (int k = 0; k < 3; ++k) row_[i++] = s.euler[k];
    for (int k = 0; k < 6; ++k) row_[i++] = s.nu[k];
    const Eigen::VectorXd actuators = plant_.Actuators();
    for (int k = 0; k < actuators.size(); ++k) row_[i++] = actuators[k];
    row_[i++] = clearance_.Measure(t, s, motion_.states());
    if (world_.reference.active()) {
      const Vec3 ref = world_.reference.Position(t);
      for (int k = 0; k < 3; ++k) row_[i++] = ref[k];
    }
    trajectory_.Append(row_.data());
    outputs_.Obstacles(t, motion_.states());
  }

  void Fault(double t, const std::string& what) {
    metrics_.stop_reason = "fault";
    metrics_.fault_time_s = t;
    metrics_.fault = what;
    log_.Line(t, "fault: " + what);
  }

  void Finish() {
    metrics_.completed = metrics_.stop_reason == "duration" || metrics_.stop_reason == "goal";
    clearance_.Report(&metrics_);
    for (const std::string& warning : saturation_.Report(metrics_.sim_time_s, &metrics_)) {
      log_.Line(metrics_.sim_time_s, warning);
    }
    if (controller_) controller_->ReportMetrics(&metrics_.controller_metrics);
    metrics_.expectations = EvaluateExpectations(spec_.expect, metrics_, trajectory_);
    for (const ExpectationResult& e : metrics_.expectations) {
      if (!e.ok) {
        std::ostringstream line;
        line << "expectation failed: " << e.name << ": expected " << e.expected << ", got "
             << e.actual;
        log_.Line(metrics_.sim_time_s, line.str());
      }
    }
    trajectory_.Commit();
    outputs_.Commit();
    WriteFileAtomically(options_.out_dir / run_files::kMetrics, MetricsToJson(metrics_));
    WriteFileAtomically(options_.out_dir / run_files::kLog, log_.text());
  }

  const World& world_;
  const WorldSpec& spec_;
  const RunOptions& options_;
  Plant plant_;
  MeasurementNoise noise_;
  ObstacleMotion motion_;
  ClearanceTracker clearance_;
  TrajectoryRecorder trajectory_;
  ControlOutputs outputs_;
  ProgressReporter progress_;
  SaturationMonitor saturation_;
  std::unique_ptr<Controller> controller_;
  RunMetrics metrics_;
  RunLog log_;
  std::vector<double> row_;
  long output_every_ = 1;
  double tracking_sum_ = 0.0;
  long tracking_count_ = 0;
};

}  // namespace

RunResult RunSimulation(const World& world, const RunOptions& options) {
  Simulation simulation(world, options);
  return simulation.Run();
}

}  // namespace auvsim
