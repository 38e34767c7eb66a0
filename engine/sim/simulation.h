#pragma once
// The one closed loop: plant, obstacle motion, clearance monitoring, measurement noise, the
// controller hook and the monitors (trajectory and plan recording, actuator saturation, goal and
// tracking figures, expectations), stepped one control period at a time on fixed time grids.
//
//   Simulation sim(world, controller);   // or without a controller: commands come from outside
//   sim.Reset(seed);
//   while (!sim.done()) sim.Step();      // or sim.Step(command) / sim.AdvanceTo(t)
//   RunMetrics m = sim.Finish();          // then WriteRunFolder(sim, dir) (run_folder.h)
//
// One control period: the controller (or the caller) sees ControlRequest() — the time, the
// measured state (noise drawn once per period), the applied actuator values and the obstacles —
// and its command is held for period * physics.rate substeps. The run is done when the mission
// duration is used up, the goal is reached with mission.stop_at_goal, a fault occurs (non-finite
// state, a controller that throws or returns a non-finite command) or Interrupt() is called.
// `auvsim run`, GP residual data collection, the benchmarks and the closed-loop tests all step
// this class; nothing else calls Plant::SetCommand.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/record/metrics.h"
#include "engine/record/trajectory_table.h"
#include "engine/sim/controller.h"
#include "engine/world/world.h"

namespace auvsim {

struct SimulationSeeds {
  unsigned plant = 0;  // ocean-current process
  unsigned noise = 0;  // measurement noise
};

struct SimulationOptions {
  std::optional<double> duration;  // s; default mission.duration
  // false: reaching the goal is recorded but never ends the run (data collection).
  bool stop_at_goal = true;
  // false: no clearance monitoring and no trajectory, plan or obstacle rows (data collection,
  // where only the states between periods matter).
  bool record = true;
};

class Simulation {
 public:
  // `world` must outlive the simulation. Without a controller only Step(command) can drive it.
  // Starts reset with the world's seed (noise.seed).
  explicit Simulation(const World& world, std::unique_ptr<Controller> controller = nullptr,
                      SimulationOptions options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Back to t = 0 with a fresh plant, noise and monitors. Reset(seed) seeds the plant and the
  // noise with `seed`, as `auvsim run --seed` does. The controller is kept with its internal
  // state (an MPC's warm start): hand in a new one with SetController for a cold start.
  void Reset(unsigned seed);
  void Reset(SimulationSeeds seeds);
  void SetController(std::unique_ptr<Controller> controller);

  // One control period with the built-in controller. Throws std::logic_error without one or
  // when done().
  void Step();
  // One control period with `command` (one value per actuator input, clamped to the limits).
  // Throws std::invalid_argument for a wrong size or a non-finite value, std::logic_error when
  // done(); nothing changes then.
  void Step(const Eigen::VectorXd& command);
  // Like Step(command), recording the plan, constraints and route that came with it; a result
  // that aborts the mission ends the run instead (stop_reason "aborted").
  void Step(const ControlResult& result);
  // Steps with the built-in controller until time() >= t or done().
  void AdvanceTo(double t);
  // Ends the run now (stop_reason "interrupted"), e.g. on SIGINT.
  void Interrupt();
  // Ends the run now as a fault (stop_reason "fault"), e.g. when its controller cannot be built.
  void Fault(const std::string& what);
  // Evaluates the monitors and expectations into the final metrics (wall time since the last
  // Reset, controller figures, saturation); call once the run is over. Later calls return the
  // same figures.
  const RunMetrics& Finish();

  const World& world() const { return world_; }
  double time() const;
  double duration() const;
  bool done() const { return done_; }
  bool goal_reached() const { return metrics_.goal_reached.value_or(false); }
  // A contact so far (live, not only once Finish() has filled the metrics).
  bool collided() const;
  const VehicleState& state() const { return state_; }  // true state
  // What the controller sees now: time, measured state, applied actuators, obstacles.
  const ControlRequest& request() const { return request_; }
  const VehicleState& measured_state() const { return request_.measured; }
  Eigen::VectorXd actuators() const;
  const ObstacleStates& obstacles() const;
  // Hull-to-nearest-obstacle clearance at the last output row (inf without obstacles).
  double clearance() const { return clearance_; }
  // The last control period's result (command, plan, constraints); empty before the first.
  const ControlResult& last_result() const { return last_result_; }
  Controller* controller() const { return controller_.get(); }
  int num_inputs() const { return world_.NumInputs(); }

  // The run record so far (run_schema.h): rows up to now; the last row's inputs are the ones in
  // force now until the next substep.
  const TrajectoryTable& trajectory() const { return trajectory_; }
  const std::string& plan_csv() const { return plan_csv_; }
  const std::string& constraints_csv() const { return constraints_csv_; }
  const std::string& obstacles_csv() const { return obstacles_csv_; }
  // solves.csv: every step's solve figures; solved() when some step came with them.
  const std::string& solves_csv() const { return solves_csv_; }
  bool solved() const { return solved_; }
  // route.csv: every route the controller planned; routed() when there is one.
  const std::string& route_csv() const { return route_csv_; }
  bool routed() const { return routed_; }
  // plan.csv and constraints.csv belong to the run: a closed-loop controller.kind, or plans were
  // handed in.
  bool closed_loop() const;
  bool moving_obstacles() const;  // obstacles.csv belongs to the run
  const std::string& log() const { return log_; }
  const RunMetrics& metrics() const { return metrics_; }

 private:
  struct Loop;
  void BeginPeriod();
  void Advance(const Eigen::VectorXd& command, const ControlResult* result);
  void Record(double t);
  void FillPendingInputs();
  void TrackingSample(double t);
  bool GoalCheck(double t);
  void LogLine(const std::string& text);
  void Apply(ControlResult result);
  void Abort(const std::string& reason);  // the controller gave up the mission
  void RecordRoute(const std::vector<RouteWaypoint>& route);

  const World& world_;
  std::unique_ptr<Controller> controller_;
  SimulationOptions options_;
  std::unique_ptr<Loop> loop_;  // plant, noise, motion, monitors: remade by Reset
  VehicleState state_;
  ControlRequest request_;
  ControlResult last_result_;
  double clearance_ = 0.0;
  TrajectoryTable trajectory_;
  std::string plan_csv_, constraints_csv_, obstacles_csv_, route_csv_, solves_csv_;
  bool routed_ = false;
  bool solved_ = false;
  std::optional<size_t> pending_inputs_row_;  // row whose inputs the next substep decides
  std::vector<double> row_;                   // Record's buffer, reused row after row
  RunMetrics metrics_;
  std::string log_;
  bool done_ = false;
  bool finished_ = false;
  bool planned_ = false;  // some step came with a plan or constraints
  long total_substeps_ = 0;
  int substeps_per_period_ = 1;
  long output_every_ = 1;
  double tracking_sum_ = 0.0;
  long tracking_count_ = 0;
  std::chrono::steady_clock::time_point started_;  // wall clock of the last Reset
};

}  // namespace auvsim
