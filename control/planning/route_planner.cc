#include "control/planning/route_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <mutex>
#include <sstream>
#include <utility>
#include <vector>

#include "control/planning/bit_keyed_memo.h"
#include "control/planning/dubins_depth_space.h"
#include "control/planning/dubins_nearest_neighbors.h"
#include "engine/spec/scalar_parse.h"
#include "engine/world/obstacle_motion.h"

namespace auvsim {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr int kEndHeadings = 64;         // headings tried for the route's end
constexpr size_t kEndChecks = 4;         // motion checks per path state for the end
constexpr int kShortcutPasses = 8;       // shortcutting passes,
constexpr unsigned kShortcutSteps = 25;  // of this many attempts each
constexpr int kSmoothingRounds = 3;      // B-spline vertex averaging rounds at most

// OMPL seeds every RNG it creates (the planner's, its samplers', the simplifier's) from one
// process-wide seed generator, which RNG::setSeed resets. A search reseeds it and then creates
// its RNGs, so two searches on different threads would interleave their draws from it and get
// seeds that depend on thread timing. Searches therefore run one at a time in a process: the
// seed alone decides the route, whichever thread plans (VectorEnv, Python threads).
std::mutex& SearchMutex() {
  static std::mutex mutex;
  return mutex;
}

// OMPL's messages pass through to its previous handler, but for the one RNG::setSeed prints when
// it reseeds after the first search ("Random number generation already started ... will not lead
// to deterministic sampling"): reseeding under SearchMutex is what makes searches deterministic.
class ReseedQuietHandler : public ompl::msg::OutputHandler {
 public:
  explicit ReseedQuietHandler(ompl::msg::OutputHandler* next) : next_(next) {}
  void log(const std::string& text, ompl::msg::LogLevel level, const char* filename,
           int line) override {
    if (text.rfind("Random number generation already started", 0) == 0) return;
    if (next_) next_->log(text, level, filename, line);
  }

 private:
  ompl::msg::OutputHandler* next_;
};

void InstallOmplLogging() {
  static std::once_flag once;
  std::call_once(once, [] {
    // OMPL informs on every solve; the run log carries what matters.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    static ReseedQuietHandler handler(ompl::msg::getOutputHandler());
    ompl::msg::useOutputHandler(&handler);
  });
}

using Pose = DubinsDepthPose;

std::string Vector(const Vec3& v) {
  std::string out = "[";
  out += FormatDouble(v.x()) + ", " + FormatDouble(v.y()) + ", " + FormatDouble(v.z()) + "]";
  return out;
}

std::string NameOf(const ClearanceSample& c) {
  if (c.obstacle == ClearanceSample::kSeabed) return "the seabed";
  if (c.obstacle == ClearanceSample::kNothing) return "nothing";
  return "obstacles[" + std::to_string(c.obstacle) + "]";
}

// Per unit of horizontal arc length on a Dubins curve of `radius` climbing at `slope`: a bound on
// how far a point of a level hull axis reaching `reach` from the CB moves (route_planner.h).
double AxisDisplacementRate(double slope, double reach, double radius) {
  return std::sqrt(1.0 + slope * slope + std::pow(reach / radius, 2));
}

// Conservative advancement along the Dubins x linear-z motion (route_planner.h).
class ConservativeMotionValidator : public ob::MotionValidator {
 public:
  using ClearanceFn = std::function<double(const Pose&)>;
  ConservativeMotionValidator(const ob::SpaceInformationPtr& si, ClearanceFn clearance,
                              double margin, double radius, double reach, double max_slope)
      : ob::MotionValidator(si),
        clearance_(std::move(clearance)),
        margin_(margin),
        radius_(radius),
        reach_(reach),
        max_slope_(max_slope) {}

  // Memoised: RRT* checks many motions twice (a neighbour's to the new state, then the reverse
  // is a different motion, but the rewiring and the path shortening ask again), and every
  // shortening step re-checks the whole path.
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Pose a = DecodeDubinsDepth(s1), b = DecodeDubinsDepth(s2);
    return checked_.Get({a.x, a.y, a.z, a.yaw, b.x, b.y, b.z, b.yaw},
                        [&] { return Check(s1, s2, nullptr); });
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    return Check(s1, s2, &last_valid);
  }

 private:
  bool Check(const ob::State* s1, const ob::State* s2,
             std::pair<ob::State*, double>* last_valid) const {
    const auto* space = si_->getStateSpace()->as<ob::CompoundStateSpace>();
    const auto* dubins = space->getSubspace(0)->as<ob::DubinsStateSpace>();
    const ob::State* a = s1->as<ob::CompoundState>()->components[0];
    const ob::State* b = s2->as<ob::CompoundState>()->components[0];
    ob::DubinsStateSpace::DubinsPath path = dubins->dubins(a, b);
    const double horizontal = path.length() * radius_;
    const double z1 = DecodeDubinsDepth(s1).z, z2 = DecodeDubinsDepth(s2).z;
    const double dz = std::abs(z2 - z1);
    double t_valid = 0.0;
    auto fail = [&] {
      if (last_valid != nullptr) {
        if (last_valid->first != nullptr)
          si_->getStateSpace()->interpolate(s1, s2, t_valid, last_valid->first);
        last_valid->second = t_valid;
      }
      return false;
    };
    if (dz > max_slope_ * horizontal + 1e-9) return fail();
    const double slope = horizontal > 0.0 ? dz / horizontal : 0.0;
    const double total = horizontal * AxisDisplacementRate(slope, reach_, radius_);
    ob::State* state = si_->allocState();
    ob::State* se2 = state->as<ob::CompoundState>()->components[0];
    double t = 0.0;
    bool valid = true;
    while (true) {
      bool first = false;
      dubins->interpolate(a, b, t, first, path, se2);
      state->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values[0] =
          z1 + t * (z2 - z1);
      const double c = clearance_(DecodeDubinsDepth(state));
      if (!(c >= margin_ + RoutePlanner::kStepFloor)) {
        valid = false;
        break;
      }
      t_valid = t;
      if (t >= 1.0 || total <= 0.0) break;
      t = std::min(1.0, t + (c - margin_) / total);
    }
    si_->freeState(state);
    if (!valid) return fail();
    return true;
  }

  ClearanceFn clearance_;
  double margin_, radius_, reach_, max_slope_;
  mutable BitKeyedMemo<8, bool> checked_;
};

// The route's last leg, from the searched path's end (within the goal tolerance) to the goal
// itself: a turn on the spot to the leg's heading, then a straight line. Checked by the same
// conservative advancement as the search's motions, with a point of the hull's axis moving at
// most `reach` per radian of yaw and one metre per metre of the line.
bool LegKeepsMargin(const std::function<double(const Pose&)>& clearance, const Pose& from,
                    const Vec3& to, double heading, double margin, double reach) {
  const double turn = std::remainder(heading - from.yaw, 2.0 * M_PI);
  const Vec3 origin(from.x, from.y, from.z);
  const double length = (to - origin).norm();
  const double total = reach * std::abs(turn) + length;  // hull displacement over the leg
  for (double done = 0.0;;) {
    const double turned = std::min(done, reach * std::abs(turn));
    const double t = length > 0.0 ? (done - turned) / length : 0.0;
    const Vec3 p = origin + t * (to - origin);
    const double yaw = from.yaw + (reach > 0.0 ? turned / reach : 0.0) * (turn < 0 ? -1.0 : 1.0);
    const double c = clearance({p.x(), p.y(), p.z(), yaw});
    if (!(c >= margin + RoutePlanner::kStepFloor)) return false;
    if (done >= total) return true;
    done = std::min(total, done + (c - margin));
  }
}

// The goal takes any heading, but a search ends on one: the random heading of a sampled goal
// state, which shortcuts keep (they never move the path's ends), so routes ran past the goal
// and hooked back to arrive at it (seed 3 of pillar_wall: 7 m beyond it, 67 m for a 43 m
// shortest path). This re-aims the end: from the earliest path state with a shorter valid
// connection, straight to the end position at whichever of kEndHeadings headings makes the
// connection shortest (the first kEndChecks of them that are shorter than the path, in that
// order, motion-checked).
void FreeEndHeading(const ob::SpaceInformationPtr& si, og::PathGeometric* path) {
  std::vector<ob::State*>& states = path->getStates();
  if (states.size() < 2) return;
  std::vector<double> tail(states.size(), 0.0);  // path length from each state to the end
  for (size_t i = states.size() - 1; i-- > 0;)
    tail[i] = tail[i + 1] + si->distance(states[i], states[i + 1]);
  const Pose end = DecodeDubinsDepth(states.back());
  ob::State* candidate = si->allocState();
  std::vector<std::pair<double, double>> options;  // (connection length, heading)
  for (size_t i = 0; i + 1 < states.size(); ++i) {
    options.clear();
    for (int k = 0; k < kEndHeadings; ++k) {
      Pose p = end;
      p.yaw = -M_PI + 2.0 * M_PI * k / kEndHeadings;
      EncodeDubinsDepth(p, candidate);
      const double length = si->distance(states[i], candidate);
      if (length < tail[i] - 1e-9) options.emplace_back(length, p.yaw);
    }
    std::sort(options.begin(), options.end());
    for (size_t k = 0; k < options.size() && k < kEndChecks; ++k) {
      Pose p = end;
      p.yaw = options[k].second;
      EncodeDubinsDepth(p, candidate);
      if (!si->checkMotion(states[i], candidate)) continue;
      for (size_t j = i + 1; j < states.size(); ++j) si->freeState(states[j]);
      states.resize(i + 1);
      states.push_back(candidate);
      return;
    }
  }
  si->freeState(candidate);
}

// RRT* with DubinsNearestNeighbors, exact where OMPL's default (GNAT) is approximate.
class DubinsRRTstar : public og::RRTstar {
 public:
  DubinsRRTstar(const ob::SpaceInformationPtr& si, double radius)
      : og::RRTstar(si), radius_(radius) {}
  void setup() override {
    if (!nn_) nn_ = std::make_shared<DubinsNearestNeighbors<Motion*>>(radius_);
    og::RRTstar::setup();
  }

 private:
  double radius_;
};

// The goal: any heading at the goal position (depth only in 3-D), within the goal tolerance.
class PositionGoal : public ob::GoalSampleableRegion {
 public:
  PositionGoal(const ob::SpaceInformationPtr& si, const Vec3& goal, double route_z, bool three_d,
               double tolerance)
      : ob::GoalSampleableRegion(si), goal_(goal), route_z_(route_z), three_d_(three_d) {
    setThreshold(tolerance);
  }
  double distanceGoal(const ob::State* state) const override {
    const Pose p = DecodeDubinsDepth(state);
    return std::sqrt(std::pow(p.x - goal_.x(), 2) + std::pow(p.y - goal_.y(), 2) +
                     (three_d_ ? std::pow(p.z - goal_.z(), 2) : 0.0));
  }
  void sampleGoal(ob::State* state) const override {
    EncodeDubinsDepth(
        {goal_.x(), goal_.y(), three_d_ ? goal_.z() : route_z_, rng_.uniformReal(-M_PI, M_PI)},
        state);
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned>::max(); }

 private:
  Vec3 goal_;
  double route_z_;
  bool three_d_;
  mutable ompl::RNG rng_;
};

}  // namespace

RoutePlanner::RoutePlanner(const World& world, double turning_radius, bool three_d)
    : world_(world),
      spec_(world.spec.mission.planner),
      radius_(turning_radius),
      three_d_(three_d),
      clearance_(world) {
  InstallOmplLogging();
}

RoutePlanner::~RoutePlanner() = default;

ObstacleStates RoutePlanner::StaticObstacles(const World& world) {
  ObstacleStates out;
  const ObstacleMotion motion(world.spec);
  for (const ObstacleState& s : motion.states()) {
    if (s.motion_velocity.isZero()) out.push_back(s);
  }
  return out;
}

double RoutePlanner::Clearance(const Vec3& position, double heading,
                               const ObstacleStates& obstacles) const {
  return BoundedClearance(position, heading, obstacles, kInf);
}

double RoutePlanner::BoundedClearance(const Vec3& position, double heading,
                                      const ObstacleStates& obstacles, double needed) const {
  VehicleState s;
  s.position = position;
  s.euler = Vec3(0.0, 0.0, heading);
  return clearance_.BoundedClearance(s, obstacles, needed);
}

double RoutePlanner::DisplacementRate(double slope) const {
  return AxisDisplacementRate(slope, clearance_.AxisReach(), radius_);
}

PlanOutcome RoutePlanner::Plan(const Vec3& start, double heading, const Vec3& goal,
                               const ObstacleStates& obstacles) const {
  auto started = std::chrono::steady_clock::now();
  PlanOutcome out;
  const double margin = spec_.clearance_margin;
  const double route_z = start.z();
  const Vec3 target(goal.x(), goal.y(), three_d_ ? goal.z() : route_z);
  out.straight_line_m = (target - start).norm();
  const double tolerance = world_.spec.mission.goal ? world_.spec.mission.goal->tolerance : 1.0;
  auto elapsed_ms = [&] {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
        .count();
  };
  auto describe = [&](const Vec3& p, double yaw) {
    VehicleState s;
    s.position = p;
    s.euler = Vec3(0.0, 0.0, yaw);
    const ClearanceSample c = clearance_.Measure(s, obstacles);
    return "hull clearance " + FormatDouble(c.clearance) + " m to " + NameOf(c);
  };
  const std::string margin_text = "clearance margin " + FormatDouble(margin) + " m";

  // Poses the search cannot start from or end at: say so instead of searching.
  if (Clearance(start, heading, obstacles) < margin + kStepFloor) {
    out.reason = "the start pose " + Vector(start) + " is inside the " + margin_text + " (" +
                 describe(start, heading) + ")";
    out.planning_ms = elapsed_ms();
    return out;
  }
  bool goal_reachable = false;
  for (int k = 0; k < 16 && !goal_reachable; ++k) {
    goal_reachable = Clearance(target, k * M_PI / 8, obstacles) >= margin + kStepFloor;
  }
  if (!goal_reachable) {
    out.reason = "the goal " + Vector(target) + " is inside the " + margin_text +
                 " at every heading (" + describe(target, 0.0) + ")";
    out.planning_ms = elapsed_ms();
    return out;
  }

  const auto waiting = std::chrono::steady_clock::now();
  const std::lock_guard<std::mutex> one_search_at_a_time(SearchMutex());
  started += std::chrono::steady_clock::now() - waiting;  // neither the time nor the cap counts it
  ompl::RNG::setSeed(spec_.seed);
  auto dubins = std::make_shared<ob::DubinsStateSpace>(radius_);
  ob::RealVectorBounds xy(2);
  xy.setLow(0, std::min(start.x(), target.x()) - spec_.bounds_margin);
  xy.setHigh(0, std::max(start.x(), target.x()) + spec_.bounds_margin);
  xy.setLow(1, std::min(start.y(), target.y()) - spec_.bounds_margin);
  xy.setHigh(1, std::max(start.y(), target.y()) + spec_.bounds_margin);
  dubins->setBounds(xy);
  auto depth = std::make_shared<ob::RealVectorStateSpace>(1);
  if (three_d_) {
    const double seabed = world_.spec.environment.seabed_depth;
    const double low = std::max(0.0, std::min(start.z(), target.z()) - spec_.bounds_margin);
    double high = std::max(start.z(), target.z()) + spec_.bounds_margin;
    if (std::isfinite(seabed)) high = std::min(high, seabed);
    depth->setBounds(low, std::max(high, low + 1e-3));
  } else {
    // The horizontal model holds the start depth: a degenerate depth interval.
    depth->setBounds(route_z - 1e-9, route_z + 1e-9);
  }
  auto space = std::make_shared<DubinsDepthSpace>(dubins, depth);

  auto si = std::make_shared<ob::SpaceInformation>(space);
  // Exact below margin + kStepFloor, a lower bound above: the same validity decisions as the
  // exact clearance, and a conservative step no longer than the exact one.
  // Memoised: a motion's first pose is a state whose clearance an earlier check measured.
  auto memo = std::make_shared<BitKeyedMemo<4, double>>();
  auto pose_clearance = [this, &obstacles, margin, memo](const Pose& p) {
    return memo->Get({p.x, p.y, p.z, p.yaw}, [&] {
      return BoundedClearance(Vec3(p.x, p.y, p.z), p.yaw, obstacles, margin + kStepFloor);
    });
  };
  si->setStateValidityChecker([pose_clearance, margin](const ob::State* s) {
    return pose_clearance(DecodeDubinsDepth(s)) >= margin + kStepFloor;
  });
  const double max_slope = three_d_ ? std::tan(spec_.max_climb_angle) : kInf;
  si->setMotionValidator(std::make_shared<ConservativeMotionValidator>(
      si, pose_clearance, margin, radius_, clearance_.AxisReach(), max_slope));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start_state(space);
  EncodeDubinsDepth({start.x(), start.y(), route_z, heading}, start_state.get());
  pdef->addStartState(start_state);
  pdef->setGoal(std::make_shared<PositionGoal>(si, goal, route_z, three_d_, tolerance));
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  ob::PlannerPtr planner;
  if (spec_.kind == "prm_star") {
    planner = std::make_shared<og::LazyPRMstar>(si);
  } else {
    planner = std::make_shared<DubinsRRTstar>(si, radius_);
  }
  planner->setProblemDefinition(pdef);
  planner->setup();

  const long budget = spec_.iterations;
  const auto deadline = started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(spec_.time_budget));
  long count = 0;
  bool capped = false;
  const ob::PlannerTerminationCondition ptc([&] {
    if (count >= budget) return true;
    ++count;
    if (std::chrono::steady_clock::now() > deadline) capped = true;
    return capped;
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  out.iterations = count;
  out.time_capped = capped;

  const std::string search =
      FormatDouble(static_cast<double>(count)) + " iterations of " + spec_.kind + " (" +
      margin_text + ", turning radius " + FormatDouble(radius_) + " m" +
      (capped ? ", cut short by the " + FormatDouble(spec_.time_budget) + " s time cap"
              : std::string()) +
      ")";
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
    std::ostringstream reason;
    reason << "no collision-free route from " << Vector(start) << " to " << Vector(target) << " in "
           << search;
    if (pdef->hasApproximateSolution()) {
      reason << "; the search came no closer than " << FormatDouble(pdef->getSolutionDifference())
             << " m to the goal";
    }
    out.reason = reason.str();
    out.planning_ms = elapsed_ms();
    return out;
  }

  og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
  og::PathSimplifier simplifier(si, pdef->getGoal());
  // RRT*'s path after a few hundred iterations on Dubins curves still winds and ends on a goal
  // sample's random heading (FreeEndHeading). OMPL's simplifiers assume what Dubins curves lack:
  // reduceVertices and smoothBSpline keep any valid change, though a direct Dubins connection
  // can be a full turn longer than the states it replaces (no triangle inequality), and
  // shortcutPath and smoothBSpline keep the pieces of a split segment unchecked, though the
  // Dubins curve between a segment's start and an interpolated state on it need not be that
  // segment's piece (pillar_wall, seed 3: a shortcut went through the wall, clearance -0.49 m).
  // So every change is kept only when the whole path is shorter and every segment of it passes
  // the motion check; shortcutting runs in kShortcutPasses passes so one bad pass costs little.
  auto valid = [&si](const og::PathGeometric& p) {
    for (size_t i = 0; i + 1 < p.getStateCount(); ++i) {
      if (!si->checkMotion(p.getState(i), p.getState(i + 1))) return false;
    }
    return true;
  };
  auto keep_if_better = [&](const std::function<void(og::PathGeometric*)>& change) {
    og::PathGeometric changed(path);
    change(&changed);
    if (!(changed.length() < path.length()) || !valid(changed)) return false;
    path = changed;
    return true;
  };
  keep_if_better([&](og::PathGeometric* p) { FreeEndHeading(si, p); });
  keep_if_better([&](og::PathGeometric* p) { simplifier.reduceVertices(*p); });
  for (int pass = 0; pass < kShortcutPasses; ++pass) {
    keep_if_better([&](og::PathGeometric* p) { simplifier.shortcutPath(*p, kShortcutSteps); });
  }
  keep_if_better([&](og::PathGeometric* p) { FreeEndHeading(si, p); });
  for (int round = 0; round < kSmoothingRounds; ++round) {
    if (!keep_if_better([&](og::PathGeometric* p) { simplifier.smoothBSpline(*p, 1); })) break;
  }
  const auto count_poses = static_cast<unsigned>(std::ceil(path.length() / kRouteSpacing)) + 1;
  path.interpolate(std::max(2u, count_poses));

  std::vector<RoutePose> poses;
  poses.reserve(path.getStateCount() + 1);
  for (const ob::State* s : path.getStates()) {
    const Pose p = DecodeDubinsDepth(s);
    poses.push_back({Vec3(p.x, p.y, p.z), p.yaw});
  }
  // The goal region ends the path within the tolerance: finish at the goal itself when the last
  // leg there keeps the margin too (else the route ends where the search did, inside the goal
  // tolerance).
  const Vec3 end = poses.back().position;
  if ((target - end).norm() > 1e-9) {
    const Vec3 d = target - end;
    const double leg_heading =
        std::hypot(d.x(), d.y()) > 1e-9 ? std::atan2(d.y(), d.x()) : poses.back().heading;
    const Pose from{end.x(), end.y(), end.z(), poses.back().heading};
    if (LegKeepsMargin(pose_clearance, from, target, leg_heading, margin, clearance_.AxisReach())) {
      poses.push_back({target, leg_heading});
    }
  }
  for (const RoutePose& p : poses) {
    out.route_min_clearance_m =
        std::min(out.route_min_clearance_m, Clearance(p.position, p.heading, obstacles));
  }
  out.route = Route(std::move(poses));
  out.found = true;
  out.planning_ms = elapsed_ms();
  return out;
}

}  // namespace auvsim
