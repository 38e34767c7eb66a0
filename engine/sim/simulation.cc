#include "engine/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "engine/plant/measurement_noise.h"
#include "engine/plant/plant.h"
#include "engine/record/csv_writer.h"
#include "engine/record/run_schema.h"
#include "engine/sim/clearance_scheduler.h"
#include "engine/sim/expectations.h"
#include "engine/sim/saturation_monitor.h"
#include "engine/world/obstacle_motion.h"

namespace auvsim {
namespace {

bool IsFinite(const VehicleState& s) {
  return s.position.allFinite() && s.euler.allFinite() && s.nu.allFinite();
}

std::string Describe(const VehicleState& s) {
  std::ostringstream out;
  out << "position [" << s.position.transpose() << "], attitude [" << s.euler.transpose()
      << "], velocity [" << s.nu.transpose() << "]";
  return out.str();
}

// trajectory.csv: t, the state, then the inputs.
constexpr int kFirstInputColumn = 1 + static_cast<int>(run_schema::kStateColumns.size());

std::vector<std::string> TrajectoryColumnsOf(const World& world) {
  std::vector<std::string> columns;
  for (std::string_view c :
       run_schema::TrajectoryColumns(world.NumInputs() == 6, world.reference.active())) {
    columns.emplace_back(c);
  }
  return columns;
}

}  // namespace

// The mutable state of one run, remade by Reset.
struct Simulation::Loop {
  Loop(const World& world, SimulationSeeds seeds)
      : plant(world.spec.vehicle, world.spec.environment, world.spec.physics, seeds.plant),
        noise(world.spec.noise.measurement_variance, seeds.noise),
        motion(world.spec),
        clearance(world),
        saturation(world.spec.vehicle.actuation) {}

  Plant plant;
  MeasurementNoise noise;
  ObstacleMotion motion;
  ClearanceScheduler clearance;
  SaturationMonitor saturation;
};

Simulation::Simulation(const World& world, std::unique_ptr<Controller> controller,
                       SimulationOptions options)
    : world_(world),
      controller_(std::move(controller)),
      options_(options),
      trajectory_(TrajectoryColumnsOf(world)) {
  Reset(world.spec.noise.seed);
}

Simulation::~Simulation() = default;

void Simulation::SetController(std::unique_ptr<Controller> controller) {
  controller_ = std::move(controller);
}

void Simulation::Reset(unsigned seed) { Reset(SimulationSeeds{seed, seed}); }

void Simulation::Reset(SimulationSeeds seeds) {
  const WorldSpec& spec = world_.spec;
  loop_ = std::make_unique<Loop>(world_, seeds);
  trajectory_ = TrajectoryTable(TrajectoryColumnsOf(world_));
  obstacles_csv_.clear();
  plan_csv_ = CsvHeader(run_schema::kPlanColumns);
  constraints_csv_ = CsvHeader(run_schema::kConstraintColumns);
  route_csv_ = CsvHeader(run_schema::kRouteColumns);
  solves_csv_ = CsvHeader(run_schema::kSolveColumns);
  routed_ = false;
  solved_ = false;
  planned_ = false;
  if (moving_obstacles()) obstacles_csv_ = CsvHeader(run_schema::kObstacleColumns);
  pending_inputs_row_.reset();
  last_result_ = ControlResult();
  log_.clear();
  done_ = false;
  finished_ = false;
  tracking_sum_ = 0.0;
  tracking_count_ = 0;
  started_ = std::chrono::steady_clock::now();
  clearance_ = kInf;

  metrics_ = RunMetrics();
  metrics_.world = spec.name;
  metrics_.controller = spec.controller.kind;
  metrics_.seed = seeds.noise;
  metrics_.tracking_window_start_s = spec.mission.tracking_window_start;
  metrics_.stop_reason = "duration";

  substeps_per_period_ =
      std::max(1, static_cast<int>(std::lround(spec.controller.period * spec.physics.rate)));
  output_every_ = std::max(1L, std::lround(spec.physics.rate / spec.physics.output_rate));
  total_substeps_ = std::lround(duration() * spec.physics.rate);

  state_ = loop_->plant.State();
  if (options_.record) Record(0.0);
  BeginPeriod();
}

double Simulation::time() const { return loop_->plant.time(); }

double Simulation::duration() const {
  return options_.duration.value_or(world_.spec.mission.duration);
}

bool Simulation::collided() const { return loop_->clearance.collisions() > 0; }

Eigen::VectorXd Simulation::actuators() const { return loop_->plant.Actuators(); }

const ObstacleStates& Simulation::obstacles() const { return loop_->motion.states(); }

bool Simulation::closed_loop() const {
  return options_.record && (world_.spec.controller.kind != "open_loop" || planned_);
}

bool Simulation::moving_obstacles() const { return options_.record && loop_->motion.any_motion(); }

// The start of a control period at time(): tracking figures, the goal, and what the controller
// sees (the measurement is drawn even when the run is over, so the last state can be observed).
void Simulation::BeginPeriod() {
  const double t = time();
  TrackingSample(t);
  const bool out_of_time = metrics_.steps >= total_substeps_;
  request_.t = t;
  request_.measured = loop_->noise.Apply(state_);
  request_.applied = loop_->plant.Actuators();
  request_.obstacles = &loop_->motion.states();
  if (!out_of_time) loop_->saturation.Observe(t, world_.spec.controller.period, request_.applied);
  metrics_.sim_time_s = t;
  if (GoalCheck(t) || out_of_time) done_ = true;
}

void Simulation::Step() {
  if (!controller_) throw std::logic_error("Simulation::Step(): no built-in controller");
  if (done_) throw std::logic_error("Simulation::Step(): the run is over");
  ControlResult result;
  try {
    result = controller_->Compute(request_);
    for (const std::string& line : controller_->DrainLog()) LogLine(line);
    if (result.command.size() != num_inputs() || !result.command.allFinite()) {
      throw std::runtime_error("controller returned a non-finite or wrongly sized command");
    }
  } catch (const std::exception& e) {
    Fault(std::string("internal failure: ") + e.what());
    return;
  }
  Apply(std::move(result));
}

void Simulation::Step(const Eigen::VectorXd& command) {
  ControlResult result;
  result.command = command;
  Step(result);
}

void Simulation::Step(const ControlResult& result) {
  if (done_) throw std::logic_error("Simulation::Step(command): the run is over");
  const Eigen::VectorXd& command = result.command;
  if (command.size() != num_inputs()) {
    throw std::invalid_argument("Simulation::Step: expected a command of " +
                                std::to_string(num_inputs()) + " actuator inputs, got " +
                                std::to_string(command.size()));
  }
  if (!command.allFinite()) {
    throw std::invalid_argument("Simulation::Step: the command has a non-finite value");
  }
  Apply(result);
}

// A result from the built-in controller or handed in: its route is recorded, then the mission
// is aborted or the command applied for one period.
void Simulation::Apply(ControlResult result) {
  RecordRoute(result.route);
  if (!result.abort_mission.empty()) {
    Abort(result.abort_mission);
  } else {
    Advance(result.command, &result);
  }
  last_result_ = std::move(result);
}

void Simulation::Advance(const Eigen::VectorXd& command, const ControlResult* result) {
  Loop& loop = *loop_;
  const double t = time();
  loop.plant.SetCommand(command);
  if (options_.record && result != nullptr) {
    planned_ = planned_ || !result->predicted_positions.empty() || !result->constraints.empty();
    for (size_t k = 0; k < result->predicted_positions.size(); ++k) {
      const Vec3& p = result->predicted_positions[k];
      const double row[] = {t, static_cast<double>(k), p.x(), p.y(), p.z()};
      AppendCsvRow(&plan_csv_, row, 5);
    }
    for (const ActiveConstraint& c : result->constraints) {
      AppendNumber(&constraints_csv_, t);
      constraints_csv_.push_back(',');
      constraints_csv_.append(std::to_string(c.obstacle))
          .append(c.cylinder ? ",cylinder," : ",ellipsoid,");
      const Eigen::Quaterniond& q = c.orientation;
      const double row[] = {c.center.x(), c.center.y(), c.center.z(), c.radii.x(), c.radii.y(),
                            c.radii.z(),  q.w(),        q.x(),        q.y(),       q.z()};
      AppendCsvRow(&constraints_csv_, row, 10);
    }
    if (result->solve) {
      solved_ = true;
      const double row[] = {t, result->solve->wall_ms,
                            static_cast<double>(result->solve->iterations),
                            result->solve_failed ? 1.0 : 0.0, result->nominal_fallback ? 1.0 : 0.0};
      AppendCsvRow(&solves_csv_, row, 5);
    }
  }

  const double h = loop.plant.substep();
  const int n =
      static_cast<int>(std::min<long>(substeps_per_period_, total_substeps_ - metrics_.steps));
  bool fault = false;
  loop.plant.Advance(n, [&] {
    if (fault) return;
    ++metrics_.steps;
    const VehicleState before = state_;
    state_ = loop.plant.State();
    if (!IsFinite(state_)) {
      fault = true;
      return;
    }
    FillPendingInputs();
    loop.motion.Advance(h, before);
    if (!options_.record) return;
    loop.clearance.AfterSubstep(loop.plant.time(), h, before, state_, loop.motion.states());
    if (metrics_.steps % output_every_ == 0) Record(loop.plant.time());
  });
  if (fault) {
    metrics_.sim_time_s = time();
    Fault("non-finite vehicle state: " + Describe(loop.plant.State()));
    return;
  }
  ++metrics_.control_steps;
  BeginPeriod();
}

void Simulation::AdvanceTo(double t) {
  while (!done_ && time() < t) Step();
}

void Simulation::Interrupt() {
  if (done_) return;
  metrics_.stop_reason = "interrupted";
  done_ = true;
  LogLine("interrupted: stopping with the files written so far");
}

// A route planned now (recorded even when the mission is then aborted).
void Simulation::RecordRoute(const std::vector<RouteWaypoint>& route) {
  if (!options_.record || route.empty()) return;
  routed_ = true;
  for (size_t i = 0; i < route.size(); ++i) {
    const RouteWaypoint& w = route[i];
    const double row[] = {time(),         static_cast<double>(i), w.position.x(),
                          w.position.y(), w.position.z(),         w.heading};
    AppendCsvRow(&route_csv_, row, std::size(row));
  }
}

// A trajectory row at `t` (the state now); its inputs are the ones the next substep applies.
void Simulation::Record(double t) {
  const Loop& loop = *loop_;
  std::vector<double>& row = row_;
  row.clear();
  row.push_back(t);
  for (int k = 0; k < 3; ++k) row.push_back(state_.position[k]);
  for (int k = 0; k < 3; ++k) row.push_back(state_.euler[k]);
  for (int k = 0; k < 6; ++k) row.push_back(state_.nu[k]);
  const Eigen::VectorXd actuators = loop.plant.Actuators();
  for (int k = 0; k < actuators.size(); ++k) row.push_back(actuators[k]);
  clearance_ = loop_->clearance.Measure(t, state_, loop.motion.states());
  row.push_back(clearance_);
  if (world_.reference.active()) {
    const Vec3 ref = world_.reference.Position(t);
    for (int k = 0; k < 3; ++k) row.push_back(ref[k]);
  }
  trajectory_.Append(row.data());
  pending_inputs_row_ = trajectory_.rows() - 1;
  if (moving_obstacles()) {
    for (const ObstacleState& s : loop.motion.states()) {
      const double cells[] = {t, static_cast<double>(s.id), s.position.x(), s.position.y(),
                              s.position.z()};
      AppendCsvRow(&obstacles_csv_, cells, 5);
    }
  }
}

// The substep just taken started at the pending row's time: its actuator values are that row's.
void Simulation::FillPendingInputs() {
  if (!pending_inputs_row_) return;
  const Eigen::VectorXd actuators = loop_->plant.Actuators();
  for (int k = 0; k < actuators.size(); ++k) {
    trajectory_.Set(*pending_inputs_row_, kFirstInputColumn + k, actuators[k]);
  }
  pending_inputs_row_.reset();
}

void Simulation::TrackingSample(double t) {
  if (!world_.reference.active() || t < world_.spec.mission.tracking_window_start) return;
  const double error = (state_.position - world_.reference.Position(t)).norm();
  tracking_sum_ += error;
  ++tracking_count_;
  metrics_.tracking_error_mean_m = tracking_sum_ / tracking_count_;
  metrics_.tracking_error_max_m = std::max(metrics_.tracking_error_max_m.value_or(0.0), error);
}

// Records the goal figures at `t`; true when reaching it ends the run.
bool Simulation::GoalCheck(double t) {
  const auto& goal = world_.spec.mission.goal;
  if (!goal) return false;
  const double distance = (state_.position - goal->position).norm();
  metrics_.final_goal_distance_m = distance;
  if (!metrics_.goal_reached.value_or(false)) {
    metrics_.goal_reached = distance <= goal->tolerance;
    if (*metrics_.goal_reached) {
      metrics_.time_to_goal_s = t;
      LogLine("goal reached");
    }
  }
  if (*metrics_.goal_reached && world_.spec.mission.stop_at_goal && options_.stop_at_goal) {
    metrics_.stop_reason = "goal";
    return true;
  }
  return false;
}

void Simulation::Abort(const std::string& reason) {
  metrics_.stop_reason = "aborted";
  metrics_.abort_reason = reason;
  done_ = true;
  LogLine("mission aborted: " + reason);
}

void Simulation::Fault(const std::string& what) {
  metrics_.stop_reason = "fault";
  metrics_.fault_time_s = time();
  metrics_.fault = what;
  done_ = true;
  LogLine("fault: " + what);
}

void Simulation::LogLine(const std::string& text) {
  char stamp[32];
  std::snprintf(stamp, sizeof(stamp), "[t=%9.3f] ", time());
  log_.append(stamp).append(text).push_back('\n');
}

const RunMetrics& Simulation::Finish() {
  if (finished_) return metrics_;
  finished_ = true;
  done_ = true;
  metrics_.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  metrics_.completed = metrics_.stop_reason == "duration" || metrics_.stop_reason == "goal";
  loop_->clearance.Report(&metrics_);
  for (const std::string& warning : loop_->saturation.Report(metrics_.sim_time_s, &metrics_)) {
    LogLine(warning);
  }
  if (controller_) controller_->ReportMetrics(&metrics_.controller_metrics);
  metrics_.expectations = EvaluateExpectations(world_.spec.expect, metrics_, trajectory_);
  for (const ExpectationResult& e : metrics_.expectations) {
    if (!e.ok) {
      std::ostringstream line;
      line << "expectation failed: " << e.name << ": expected " << e.expected << ", got "
           << e.actual;
      LogLine(line.str());
    }
  }
  return metrics_;
}

}  // namespace auvsim
