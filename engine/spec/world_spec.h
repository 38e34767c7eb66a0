#pragma once
// The world file as plain structs (Drake style): in-class defaults and one Serialize visitor
// per struct that names every key. The same visitor drives reading (strict: unknown keys are
// rejected, checks applied with file:line:col) and writing (world.resolved.yaml).
// Units are SI, angles in radians, world frame NED (z down), body velocities [u v w p q r].
// worlds/README.md documents every key with an annotated example.

#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "engine/common/types.h"
#include "engine/spec/checks.h"
#include "engine/spec/prediction_models.h"
#include "engine/spec/remus100_coefficients.h"

namespace auvsim {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------- vehicle

struct LimitSpec {
  double min = 0.0;
  double max = 0.0;
  double rate = 0.0;  // max |d/dt| in units per second; 0 = no rate limit

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("min", &min);
    a->Visit("max", &max);
    a->Visit("rate", &rate, check::NonNegative{});
  }
};

struct ActuationSpec {
  // "underactuated": inputs [thrust N, rudder rad, stern plane rad].
  // "fully_actuated": inputs tau = [X Y Z K M N] (N, N m), applied at the CB.
  std::string kind = "underactuated";
  LimitSpec thrust{0.0, 9.0, 0.0};
  LimitSpec rudder{-0.2374, 0.2374, 0.0};  // +-13.6 deg (Prestero Table 2.2)
  LimitSpec stern{-0.2374, 0.2374, 0.0};
  bool propeller_torque = true;  // apply Kprop * T / Xprop about x
  Vec6 tau_min = (Vec6() << -50, -50, -50, -5, -20, -20).finished();
  Vec6 tau_max = (Vec6() << 50, 50, 50, 5, 20, 20).finished();

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("kind", &kind, check::OneOf{"underactuated", "fully_actuated"});
    a->Visit("thrust", &thrust);
    a->Visit("rudder", &rudder);
    a->Visit("stern", &stern);
    a->Visit("propeller_torque", &propeller_torque);
    a->Visit("tau_min", &tau_min);
    a->Visit("tau_max", &tau_max);
  }
};

// The physical envelope the loader accepts: far beyond anything a REMUS 100 or its water
// sees (top speed ~2.5 m/s, currents rarely above 2 m/s), yet small enough that the plant's
// quadratic drag and the integrators stay finite. A value outside is a range error at load,
// not a non-finite state at t = 0.1 s.
namespace envelope {
inline constexpr check::InRange kPosition{-1e6, 1e6};         // m, any NED coordinate
inline constexpr check::InRange kHeading{-1e3, 1e3};          // rad (psi may wind up)
inline constexpr check::InRange kLinearSpeed{-20.0, 20.0};    // m/s, body u, v, w
inline constexpr check::InRange kAngularRate{-10.0, 10.0};    // rad/s, body p, q, r
inline constexpr check::InRange kCurrent{-10.0, 10.0};        // m/s, each NED component
inline constexpr check::InRange kObstacleSpeed{-50.0, 50.0};  // m/s, each NED component
}  // namespace envelope

struct InitialStateSpec {
  // NED position of the CB (m), zyx Euler angles (rad), body velocities (m/s, rad/s).
  double x = 0, y = 0, z = 0;
  double phi = 0, theta = 0, psi = 0;
  double u = 0, v = 0, w = 0;
  double p = 0, q = 0, r = 0;

  VehicleState ToState() const {
    VehicleState s;
    s.position = Vec3(x, y, z);
    s.euler = Vec3(phi, theta, psi);
    s.nu << u, v, w, p, q, r;
    return s;
  }

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("x", &x, envelope::kPosition);
    a->Visit("y", &y, envelope::kPosition);
    a->Visit("z", &z, envelope::kPosition);
    a->Visit("phi", &phi, check::InRange{-3.141592653589793, 3.141592653589793});
    a->Visit("theta", &theta, check::InRange{-1.5, 1.5});
    a->Visit("psi", &psi, envelope::kHeading);
    a->Visit("u", &u, envelope::kLinearSpeed);
    a->Visit("v", &v, envelope::kLinearSpeed);
    a->Visit("w", &w, envelope::kLinearSpeed);
    a->Visit("p", &p, envelope::kAngularRate);
    a->Visit("q", &q, envelope::kAngularRate);
    a->Visit("r", &r, envelope::kAngularRate);
  }
};

struct HullSpec {
  // "capsule": cylinder of `diameter` with hemispherical ends, total length `length`,
  // centred `center_offset` m ahead of the CB along body x.
  std::string shape = "capsule";
  double length = 1.33;
  double diameter = 0.191;
  double center_offset = 0.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("shape", &shape, check::OneOf{"capsule"});
    a->Visit("length", &length, check::Positive{});
    a->Visit("diameter", &diameter, check::Positive{});
    a->Visit("center_offset", &center_offset);
  }
};

struct VehicleSpec {
  std::string model = "remus100";
  Remus100Coefficients coefficients;
  ActuationSpec actuation;
  InitialStateSpec initial;
  HullSpec hull;
  // A neutrally ballasted payload of this fraction of the dry mass (WithPayload): the plant's
  // weight, buoyancy and inertias are the table's times 1 + payload_fraction.
  double payload_fraction = 0.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("model", &model, check::OneOf{"remus100"});
    a->Visit("coefficients", &coefficients);
    a->Visit("payload_fraction", &payload_fraction, check::InRange{0.0, 1.0});
    a->Visit("actuation", &actuation);
    a->Visit("initial", &initial);
    a->Visit("hull", &hull);
  }
};

// ---------------------------------------------------------------- environment

struct GaussMarkovSpec {
  // Each NED component: dv = -v/time_constant dt + sigma*sqrt(2/time_constant) dW, so the
  // stationary standard deviation is sigma. time_constant 0 disables it.
  double time_constant = 0.0;  // s
  double sigma = 0.0;          // m/s

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("time_constant", &time_constant, check::NonNegative{});
    a->Visit("sigma", &sigma, check::InRange{0.0, 10.0});
  }
};

struct CurrentSpec {
  Vec3 velocity = Vec3::Zero();  // constant part, NED, m/s
  GaussMarkovSpec gauss_markov;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("velocity", &velocity, envelope::kCurrent);
    a->Visit("gauss_markov", &gauss_markov);
  }
};

struct EnvironmentSpec {
  double water_density = 1030.0;  // kg/m^3
  CurrentSpec current;
  double seabed_depth = kInf;  // z of a flat seabed (NED, down positive); .inf = none

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("water_density", &water_density, check::Positive{});
    a->Visit("current", &current);
    a->Visit("seabed_depth", &seabed_depth, check::Positive{}, check::AllowInfinite{});
  }
};

// ---------------------------------------------------------------- obstacles

struct MotionSpec {
  Vec3 velocity = Vec3::Zero();  // NED, m/s; zero = static
  // The obstacle starts moving when the vehicle's CB comes within trigger_distance (the paper's
  // `esp`); 0 = moves from t = 0.
  double trigger_distance = 0.0;
  // "passed": stops once the vehicle has passed it (its position relative to the obstacle has a
  // positive component along the vehicle's heading); "never": keeps moving.
  std::string stop = "passed";

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("velocity", &velocity, envelope::kObstacleSpeed);
    a->Visit("trigger_distance", &trigger_distance, check::NonNegative{});
    a->Visit("stop", &stop, check::OneOf{"passed", "never"});
  }
};

struct EllipsoidSpec {
  static constexpr const char* kKey = "ellipsoid";
  Vec3 position = Vec3::Zero();  // NED centre
  Vec3 radii = Vec3::Ones();     // semi-axes along NED x, y, z
  MotionSpec motion;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("position", &position, envelope::kPosition);
    a->Visit("radii", &radii, check::Positive{});
    a->Visit("motion", &motion);
  }
};

// Vertical elliptic cylinder: the paper's 2-D ellipse (l along x, h along y) extruded over
// `height`, centred at `position` (so it spans z in position.z +- height/2).
struct CylinderSpec {
  static constexpr const char* kKey = "cylinder";
  Vec3 position = Vec3::Zero();  // NED centre
  Eigen::Vector2d radii = Eigen::Vector2d::Ones();
  double height = 10.0;
  MotionSpec motion;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("position", &position, envelope::kPosition);
    a->Visit("radii", &radii, check::Positive{});
    a->Visit("height", &height, check::Positive{});
    a->Visit("motion", &motion);
  }
};

struct MeshSpec {
  static constexpr const char* kKey = "mesh";
  std::string file;                 // relative to the world file's folder, or to the project root
  Vec3 position = Vec3::Zero();     // NED origin of the mesh's frame
  Vec3 orientation = Vec3::Zero();  // zyx Euler (roll, pitch, yaw)
  Vec3 scale = Vec3::Ones();
  MotionSpec motion;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("file", &file);
    a->Visit("position", &position, envelope::kPosition);
    a->Visit("orientation", &orientation);
    a->Visit("scale", &scale, check::Positive{});
    a->Visit("motion", &motion);
  }
};

// A list entry is a single-key map naming the kind: `- ellipsoid: {...}`.
using ObstacleSpec = std::variant<EllipsoidSpec, CylinderSpec, MeshSpec>;

// ---------------------------------------------------------------- mission

struct GoalSpec {
  Vec3 position = Vec3::Zero();
  double tolerance = 1.0;  // m, CB distance that counts as reached

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("position", &position, envelope::kPosition);
    a->Visit("tolerance", &tolerance, check::Positive{});
  }
};

// Reference trajectories (NED position vs time).
//  spiral:   x = radius cos(omega t + phase), y = radius sin(omega t + phase), z = z0 + climb t
//  sinusoid: x = amplitude cos(omega t), y = vy t, z = z0 + vz t
//  waypoints: straight legs through `points` at constant `speed`
struct ReferenceSpec {
  std::string kind = "none";
  double radius = 10.0;
  double omega = 0.2;
  double phase = 15.0;
  double climb = 0.08;
  double z0 = 5.0;
  double amplitude = 15.0;
  double vy = 0.3;
  double vz = 0.3;
  std::vector<Vec3> points;
  double speed = 1.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("kind", &kind, check::OneOf{"none", "spiral", "sinusoid", "waypoints"});
    a->Visit("radius", &radius, check::Positive{});
    a->Visit("omega", &omega);
    a->Visit("phase", &phase);
    a->Visit("climb", &climb);
    a->Visit("z0", &z0);
    a->Visit("amplitude", &amplitude);
    a->Visit("vy", &vy);
    a->Visit("vz", &vz);
    a->Visit("points", &points);
    a->Visit("speed", &speed, check::Positive{});
  }
};

// mission.planner: a route from the start to the goal around the static obstacles and the
// seabed (control/planning/route_planner.h), which the MPC's guidance then follows. "none" keeps
// the line of sight to the goal. The budget that ends the search is the number of planner
// iterations (`iterations`: deterministic for a seed); `time_budget` is only a wall-clock safety
// cap, and a search it cuts short is reported as such.
struct PlannerReplanSpec {
  double off_route = 3.0;  // m: the CB farther than this from the route replans; 0 = never
  // A moving obstacle whose hull clearance to the route ahead (within `ahead` m) is below the
  // planner's margin replans with it frozen where it is; checked every `every` control steps.
  double ahead = 15.0;
  int every = 10;
  double min_interval = 2.0;  // s between two replans
  int max_replans = 10;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("off_route", &off_route, check::NonNegative{});
    a->Visit("ahead", &ahead, check::NonNegative{});
    a->Visit("every", &every, check::InRange{1, 100000});
    a->Visit("min_interval", &min_interval, check::NonNegative{});
    a->Visit("max_replans", &max_replans, check::InRange{0, 1000});
  }
};

struct PlannerSpec {
  std::string kind = "none";
  int iterations = 400;           // planner iterations (termination-condition checks)
  double time_budget = 10.0;      // s, wall-clock safety cap on one search
  double clearance_margin = 0.5;  // m, hull clearance every route pose keeps
  unsigned seed = 1;              // ompl::RNG seed
  double max_climb_angle = 0.35;  // rad, bound on the route's climb/dive (3-D models)
  double lookahead = 4.0;         // m, how far along the route ahead of the vehicle guidance aims
  double bounds_margin = 20.0;    // m, sampling box = start/goal box grown by this
  PlannerReplanSpec replan;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("kind", &kind, check::OneOf{"none", "rrt_star", "prm_star"});
    a->Visit("iterations", &iterations, check::InRange{1, 10000000});
    a->Visit("time_budget", &time_budget, check::Positive{});
    a->Visit("clearance_margin", &clearance_margin, check::Positive{});
    a->Visit("seed", &seed);
    a->Visit("max_climb_angle", &max_climb_angle, check::InRange{0.0, 1.2});
    a->Visit("lookahead", &lookahead, check::Positive{});
    a->Visit("bounds_margin", &bounds_margin, check::NonNegative{});
    a->Visit("replan", &replan);
  }
};

struct MissionSpec {
  double duration = 60.0;  // s
  std::optional<GoalSpec> goal;
  PlannerSpec planner;
  ReferenceSpec reference;
  double tracking_window_start = 0.0;  // s; tracking error averaged from here on
  bool stop_at_goal = true;            // end the run when the goal is reached

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("duration", &duration, check::Positive{});
    a->Visit("goal", &goal);
    a->Visit("planner", &planner);
    a->Visit("reference", &reference);
    a->Visit("tracking_window_start", &tracking_window_start, check::NonNegative{});
    a->Visit("stop_at_goal", &stop_at_goal);
  }
};

// ---------------------------------------------------------------- controller

struct ScheduleStep {
  double t = 0.0;          // s, applies from t until the next step
  Eigen::VectorXd inputs;  // one value per actuator input

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("t", &t, check::NonNegative{});
    a->Visit("inputs", &inputs, check::NonEmpty{});
  }
};

struct ObstacleSelectionSpec {
  // "nearest": the paper's rule (§3.2): the nearest obstacle within +-angle of the heading,
  // prioritised when closer than `dir`; "all": every obstacle within `range`.
  std::string mode = "nearest";
  double angle = 1.5707963267948966;
  double dir = 3.0;
  double range = 30.0;
  int max_obstacles = 4;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("mode", &mode, check::OneOf{"nearest", "all"});
    a->Visit("angle", &angle, check::InRange{0.0, 3.141592653589793});
    a->Visit("dir", &dir, check::NonNegative{});
    a->Visit("range", &range, check::Positive{});
    a->Visit("max_obstacles", &max_obstacles, check::InRange{1, 64});
  }
};

struct IpoptSpec {
  int max_iter = 50;
  // s per solve: a guard against a runaway solve, not the budget (max_iter is). A solve it
  // stops ends where the machine's speed put it, and the run stops being reproducible.
  double max_cpu_time = 10.0;
  double tol = 1e-5;
  double acceptable_tol = 1e-3;
  int print_level = 0;
  // Ipopt's linear solver: "mumps" (Debian's Ipopt), or "ldlt", our sparse LDL^T
  // (control/linalg/sparse_ldlt.h) plugged in through Ipopt's MA27 interface.
  std::string linear_solver = "ldlt";

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("max_iter", &max_iter, check::InRange{1, 100000});
    a->Visit("max_cpu_time", &max_cpu_time, check::Positive{});
    a->Visit("tol", &tol, check::Positive{});
    a->Visit("acceptable_tol", &acceptable_tol, check::Positive{});
    a->Visit("print_level", &print_level, check::InRange{0, 12});
    a->Visit("linear_solver", &linear_solver, check::OneOf{"mumps", "ldlt"});
  }
};

// How the MPC solves its problem each control period: Ipopt to convergence, or one Gauss-Newton
// SQP step (real-time iteration) on the structured QP solver of control/qp.
enum class MpcSolverKind { kIpopt, kSqpRti };
inline const std::vector<std::string_view>& EnumNames(MpcSolverKind) {
  static const std::vector<std::string_view> names = {"ipopt", "sqp_rti"};
  return names;
}

// How the MPC holds controller.mpc.state_min/max. "hard": variable bounds of the NLP (the
// paper's eq. 43; a measured state already outside keeps that level allowed). "soft": each
// finite bound a row x + s >= min (x - s <= max) at stages 1..p with its own slack s >= 0
// costing penalty * (s + s^2): an exact penalty, so a problem the hard bounds leave feasible
// keeps its solution while penalty exceeds every bound multiplier (the marginal cost of the
// bound; worlds/README.md says how the default was picked), and one they make
// infeasible still has a plan, the least violation first.
struct StateBoundsSpec {
  std::string kind = "hard";
  double penalty = 1e4;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("kind", &kind, check::OneOf{"hard", "soft"});
    a->Visit("penalty", &penalty, check::InRange{1e-3, 1e9});
  }
};

struct MpcSpec {
  // The prediction model, by its name in the table of engine/spec/prediction_models.h.
  PredictionModel model = PredictionModel::kHorizontal;
  int horizon = 15;   // p
  Eigen::VectorXd Q;  // state-error weights, one per model state (paper order)
  Eigen::VectorXd R;  // input weights
  Eigen::VectorXd S;  // input-change weights
  Eigen::VectorXd input_min, input_max;
  Eigen::VectorXd state_min, state_max;  // .inf / -.inf where unconstrained
  StateBoundsSpec state_bounds;
  ObstacleSelectionSpec obstacle_selection;
  double safety_margin = 0.3;  // m, added to the hull inflation
  double slack_penalty = 1e3;  // exact L1 penalty on obstacle- and seabed-constraint slack
  // Discrete-time CBF decay: h(x_{k+1}) >= (1 - cbf_gamma) h(x_k); 1 = the paper's plain
  // distance constraint (eq. 44), smaller values start avoiding earlier.
  double cbf_gamma = 1.0;
  int hull_balls = 3;  // balls covering the hull capsule in obstacle constraints
  MpcSolverKind solver = MpcSolverKind::kIpopt;
  IpoptSpec ipopt;
  // What the controller believes the vehicle is (its prediction models, the tracking model's
  // dynamic inversion, the nominal step GP residual training learns against): Prestero's
  // table with these overrides. Absent: vehicle.coefficients, a model that matches the plant.
  std::optional<Remus100Coefficients> nominal_coefficients;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("model", &model);
    a->Visit("horizon", &horizon, check::InRange{1, 500});
    a->Visit("Q", &Q, check::NonNegative{});
    a->Visit("R", &R, check::NonNegative{});
    a->Visit("S", &S, check::NonNegative{});
    a->Visit("input_min", &input_min);
    a->Visit("input_max", &input_max);
    a->Visit("state_min", &state_min, check::AllowInfinite{});
    a->Visit("state_max", &state_max, check::AllowInfinite{});
    a->Visit("state_bounds", &state_bounds);
    a->Visit("obstacle_selection", &obstacle_selection);
    a->Visit("safety_margin", &safety_margin, check::NonNegative{});
    a->Visit("slack_penalty", &slack_penalty, check::Positive{});
    a->Visit("cbf_gamma", &cbf_gamma, check::InRange{1e-3, 1.0});
    a->Visit("hull_balls", &hull_balls, check::InRange{1, 16});
    a->Visit("solver", &solver);
    a->Visit("ipopt", &ipopt);
    a->Visit("nominal_coefficients", &nominal_coefficients);
  }
};

// Online GP update: the transitions the vehicle sees join the training data in a sliding
// window, and the posterior (not the hyperparameters) is rebuilt every `every` control steps.
struct GpOnlineSpec {
  int window = 0;  // most recent transitions kept; 0 = no online update
  int every = 50;  // control steps between posterior rebuilds

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("window", &window, check::InRange{0, 100000});
    a->Visit("every", &every, check::InRange{1, 100000});
  }
};

struct GpSpec {
  std::string model;  // trained model file (auvsim train-gp); empty = train in-run
  int training_points = 600;
  int inducing_points = 100;
  int restarts = 3;
  double excitation_duration = 120.0;  // s of plant excitation when training in-run
  GpOnlineSpec online;
  // Cautious obstacle constraints: the GP variance is propagated along the previous plan
  // (linearized) and every obstacle is grown by this many standard deviations of the predicted
  // position at each stage. 0 = the plain mean-based constraints of the paper.
  double tightening_sigmas = 0.0;
  // After a GP-MPC solve fails and the nominal MPC's solution is applied instead, the nominal
  // MPC keeps steering this many further control steps before the GP-MPC is tried again
  // (a learned model that makes the problem infeasible tends to stay so for a while).
  int fallback_steps = 10;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("model", &model);
    a->Visit("training_points", &training_points, check::InRange{10, 100000});
    a->Visit("inducing_points", &inducing_points, check::InRange{1, 10000});
    a->Visit("restarts", &restarts, check::InRange{1, 100});
    a->Visit("excitation_duration", &excitation_duration, check::Positive{});
    a->Visit("online", &online);
    a->Visit("tightening_sigmas", &tightening_sigmas, check::InRange{0.0, 10.0});
    a->Visit("fallback_steps", &fallback_steps, check::InRange{0, 100000});
  }
};

struct ControllerSpec {
  std::string kind = "open_loop";      // "open_loop", "mpc", "gp_mpc"
  double period = 0.1;                 // T, s
  std::vector<ScheduleStep> schedule;  // open_loop
  MpcSpec mpc;                         // mpc, gp_mpc
  GpSpec gp;                           // gp_mpc

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("kind", &kind, check::OneOf{"open_loop", "mpc", "gp_mpc"});
    a->Visit("period", &period, check::Positive{});
    a->Visit("schedule", &schedule);
    a->Visit("mpc", &mpc);
    a->Visit("gp", &gp);
  }
};

// ---------------------------------------------------------------- physics, noise, outputs

struct PhysicsSpec {
  double rate = 200.0;        // physics substeps per second
  double output_rate = 20.0;  // trajectory.csv rows per second (also every control step)

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rate", &rate, check::InRange{10.0, 100000.0});
    a->Visit("output_rate", &output_rate, check::InRange{0.01, 100000.0});
  }
};

struct NoiseSpec {
  double measurement_variance = 0.0;  // added to every observed state component (paper: 1e-5)
  unsigned seed = 1;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("measurement_variance", &measurement_variance, check::NonNegative{});
    a->Visit("seed", &seed);
  }
};

// One bound on a recorded quantity: `value` of `variable` at time `at`, or its `stat`
// ("mean", "min", "max", "final") over [from, to].
struct StateExpectationSpec {
  std::string variable;  // a trajectory.csv column: u, r, phi, z, ...
  std::string stat = "mean";
  double from = 0.0;
  double to = kInf;
  double min = -kInf;
  double max = kInf;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("variable", &variable);
    a->Visit("stat", &stat, check::OneOf{"mean", "min", "max", "final"});
    a->Visit("from", &from, check::NonNegative{});
    a->Visit("to", &to, check::NonNegative{}, check::AllowInfinite{});
    a->Visit("min", &min, check::AllowInfinite{});
    a->Visit("max", &max, check::AllowInfinite{});
  }
};

struct ExpectSpec {
  std::optional<int> collisions;
  std::optional<bool> goal_reached;
  std::optional<double> max_tracking_error_m;  // bound on the windowed mean
  std::optional<double> min_clearance_m;       // lower bound
  std::optional<int> max_mpc_failures;
  // At least this many contact events (a world showing the collision a planner avoids).
  std::optional<int> min_collisions;
  // The controller gave up the mission (e.g. no route): absent = it must not.
  std::optional<bool> mission_aborted;
  std::vector<StateExpectationSpec> states;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("collisions", &collisions, check::NonNegative{});
    a->Visit("goal_reached", &goal_reached);
    a->Visit("max_tracking_error_m", &max_tracking_error_m, check::Positive{});
    a->Visit("min_clearance_m", &min_clearance_m);
    a->Visit("max_mpc_failures", &max_mpc_failures, check::NonNegative{});
    a->Visit("min_collisions", &min_collisions, check::InRange{1, 1000000});
    a->Visit("mission_aborted", &mission_aborted);
    a->Visit("states", &states);
  }
};

struct RenderSpec {
  bool enabled = true;
  int width = 640;
  int height = 480;
  double fps = 30.0;
  std::string backend = "auto";  // GL context: "auto" (EGL, else OSMesa), "egl", "osmesa"
  std::string camera = "chase";  // "chase", "top", "orbit", "fixed"
  Vec3 camera_position = Vec3(-10, 0, -5);  // "fixed": NED eye position
  Vec3 camera_target = Vec3::Zero();        // "fixed": NED look-at point
  bool frames = true;
  bool video = true;
  bool plots = true;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", &enabled);
    a->Visit("width", &width, check::InRange{16, 8192});
    a->Visit("height", &height, check::InRange{16, 8192});
    a->Visit("fps", &fps, check::InRange{1, 240});
    a->Visit("backend", &backend, check::OneOf{"auto", "egl", "osmesa"});
    a->Visit("camera", &camera, check::OneOf{"chase", "top", "orbit", "fixed"});
    a->Visit("camera_position", &camera_position);
    a->Visit("camera_target", &camera_target);
    a->Visit("frames", &frames);
    a->Visit("video", &video);
    a->Visit("plots", &plots);
  }
};

// ---------------------------------------------------------------- the world

struct WorldSpec {
  std::string name;                  // default: the file's stem
  std::vector<std::string> include;  // base files merged first (this file overrides them)
  VehicleSpec vehicle;
  EnvironmentSpec environment;
  std::vector<ObstacleSpec> obstacles;
  MissionSpec mission;
  ControllerSpec controller;
  PhysicsSpec physics;
  NoiseSpec noise;
  ExpectSpec expect;
  RenderSpec render;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("name", &name);
    a->Visit("include", &include);
    a->Visit("vehicle", &vehicle);
    a->Visit("environment", &environment);
    a->Visit("obstacles", &obstacles);
    a->Visit("mission", &mission);
    a->Visit("controller", &controller);
    a->Visit("physics", &physics);
    a->Visit("noise", &noise);
    a->Visit("expect", &expect);
    a->Visit("render", &render);
  }
};

}  // namespace auvsim
