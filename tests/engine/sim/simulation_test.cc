// The closed loop (engine/sim/simulation.h): stepping from outside and with a controller, the
// record's input convention, reset and seeds, the end conditions, and bad commands.

#include "engine/sim/simulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/record/run_record.h"
#include "engine/record/run_schema.h"
#include "engine/spec/load_world.h"
#include "tests/support/run_fixture.h"

namespace auvsim {
namespace {

// Open-loop REMUS at 200 Hz physics, 10 Hz control, 20 Hz output; a thrust rate limit so the
// applied input differs from the command within a period.
World MakeWorld(const std::vector<std::string>& overrides = {}) {
  const std::string yaml = R"(
name: simulation_test
vehicle:
  initial: {x: 0, y: 0, z: 5, u: 1.5}
  actuation:
    kind: underactuated
    thrust: {min: -10, max: 10, rate: 20}
mission:
  duration: 3
  goal: {position: [100, 0, 5], tolerance: 1}
controller: {kind: open_loop, period: 0.1}
physics: {rate: 200, output_rate: 20}
noise: {measurement_variance: 1e-4, seed: 5}
)";
  return CompileWorld(LoadWorldString(yaml, "simulation_test.yaml", overrides));
}

// A controller that asks for a constant command and counts its calls.
class ConstantController : public Controller {
 public:
  explicit ConstantController(Eigen::VectorXd command) : command_(std::move(command)) {}
  ControlResult Compute(const ControlRequest& request) override {
    ++calls;
    last_t = request.t;
    ControlResult result;
    result.command = command_;
    result.predicted_positions = {request.measured.position};
    return result;
  }
  int calls = 0;
  double last_t = -1.0;

 private:
  Eigen::VectorXd command_;
};

Eigen::VectorXd Command(double thrust, double rudder = 0.0, double stern = 0.0) {
  return Eigen::Vector3d(thrust, rudder, stern);
}

TEST(SimulationTest, StepsOneControlPeriodAndRecordsAtTheOutputRate) {
  const World world = MakeWorld();
  Simulation sim(world);
  EXPECT_DOUBLE_EQ(sim.time(), 0.0);
  EXPECT_EQ(sim.trajectory().rows(), 1u);
  sim.Step(Command(4.0));
  EXPECT_NEAR(sim.time(), 0.1, 1e-12);
  EXPECT_EQ(sim.metrics().steps, 20);
  EXPECT_EQ(sim.trajectory().rows(), 3u);  // t = 0, 0.05, 0.1
  while (!sim.done()) sim.Step(Command(4.0));
  EXPECT_NEAR(sim.time(), 3.0, 1e-9);
  EXPECT_EQ(sim.trajectory().rows(), 61u);
  EXPECT_EQ(sim.metrics().control_steps, 30);
  const RunMetrics& m = sim.Finish();
  EXPECT_TRUE(m.completed);
  EXPECT_EQ(m.stop_reason, "duration");
  EXPECT_FALSE(m.goal_reached.value_or(true));
}

// (x_t, u_t) -> x_{t+1}: the row at t holds the inputs applied from t on, so the first row holds
// the first substep's rate-limited thrust (20 N/s * 5 ms = 0.1 N), not the zero before it.
TEST(SimulationTest, TrajectoryRowHoldsTheInputsAppliedFromItsTimeOn) {
  const World world = MakeWorld();
  Simulation sim(world);
  sim.Step(Command(4.0));
  const TrajectoryTable& table = sim.trajectory();
  const int thrust = table.Column("thrust");
  ASSERT_GE(thrust, 0);
  EXPECT_NEAR(table.At(0, thrust), 0.1, 1e-12);
  EXPECT_NEAR(table.At(1, thrust), 1.1, 1e-12);  // the substep from t = 0.05 s: 11 * 0.1 N
  // The last row holds what is in force now, until the next substep decides.
  EXPECT_NEAR(table.At(2, thrust), sim.actuators()[0], 1e-12);
  sim.Step(Command(4.0));
  EXPECT_NEAR(table.At(2, thrust), 2.1, 1e-12);
}

TEST(SimulationTest, BuiltInControllerIsAskedOncePerPeriodWithTheMeasuredState) {
  const World world = MakeWorld();
  auto controller = std::make_unique<ConstantController>(Command(3.86));
  ConstantController* probe = controller.get();
  Simulation sim(world, std::move(controller));
  const VehicleState measured = sim.measured_state();
  EXPECT_NE(measured.position, sim.state().position);           // noise variance 1e-4
  EXPECT_EQ(sim.measured_state().position, measured.position);  // drawn once per period
  sim.AdvanceTo(1.0);
  EXPECT_EQ(probe->calls, 10);
  EXPECT_NEAR(probe->last_t, 0.9, 1e-12);
  EXPECT_EQ(sim.last_result().predicted_positions.size(), 1u);
  // A plan handed in is recorded, whatever the world's controller kind.
  EXPECT_TRUE(sim.closed_loop());
  EXPECT_NE(sim.plan_csv().find("\n0.9,0,"), std::string::npos);
}

TEST(SimulationTest, ResetWithTheSameSeedRepeatsTheRunAndAnotherSeedDiffers) {
  const World world = MakeWorld({"environment.current.gauss_markov.sigma=0.05",
                                 "environment.current.gauss_markov.time_constant=5"});
  auto run = [&](Simulation& sim, unsigned seed) {
    sim.Reset(seed);
    while (!sim.done()) sim.Step(Command(3.0, 0.05));
    return sim.trajectory().ToCsv();
  };
  Simulation sim(world);
  const std::string first = run(sim, 3);
  EXPECT_EQ(run(sim, 3), first);
  EXPECT_NE(run(sim, 4), first);
  Simulation other(world);
  EXPECT_EQ(run(other, 3), first);
}

TEST(SimulationTest, GoalEndsTheRunUnlessDataCollectionIgnoresIt) {
  const World world = MakeWorld({"mission.goal.position=[2, 0, 5]", "mission.goal.tolerance=0.5"});
  Simulation sim(world);
  while (!sim.done()) sim.Step(Command(4.0));
  EXPECT_TRUE(sim.goal_reached());
  EXPECT_EQ(sim.metrics().stop_reason, "goal");
  EXPECT_LT(sim.time(), 2.0);

  SimulationOptions options;
  options.stop_at_goal = false;
  options.record = false;
  Simulation collect(world, nullptr, options);
  while (!collect.done()) collect.Step(Command(4.0));
  EXPECT_TRUE(collect.goal_reached());
  EXPECT_NEAR(collect.time(), 3.0, 1e-9);
  EXPECT_EQ(collect.trajectory().rows(), 0u);
}

TEST(SimulationTest, BadCommandsAreRejectedAndChangeNothing) {
  const World world = MakeWorld();
  Simulation sim(world);
  EXPECT_THROW(sim.Step(Eigen::Vector2d(1, 0)), std::invalid_argument);
  EXPECT_THROW(sim.Step(Command(std::numeric_limits<double>::quiet_NaN())), std::invalid_argument);
  EXPECT_THROW(sim.Step(Command(std::numeric_limits<double>::infinity())), std::invalid_argument);
  EXPECT_THROW(sim.Step(), std::logic_error);  // no built-in controller
  EXPECT_DOUBLE_EQ(sim.time(), 0.0);
  EXPECT_EQ(sim.trajectory().rows(), 1u);
  while (!sim.done()) sim.Step(Command(1.0));
  EXPECT_THROW(sim.Step(Command(1.0)), std::logic_error);
}

// A controller that throws or returns NaN is a fault of the run, not a crash.
TEST(SimulationTest, ControllerFailureIsAFault) {
  const World world = MakeWorld();
  Simulation sim(world, std::make_unique<ConstantController>(Command(NAN)));
  sim.Step();
  EXPECT_TRUE(sim.done());
  const RunMetrics& m = sim.Finish();
  EXPECT_EQ(m.stop_reason, "fault");
  EXPECT_FALSE(m.completed);
  EXPECT_NE(m.fault.find("non-finite"), std::string::npos);
  EXPECT_NE(sim.log().find("fault"), std::string::npos);
}

// A result that carries a route and gives up the mission: the route goes to route.csv and the
// run ends as aborted, whether the built-in controller returned it or it was handed in.
TEST(SimulationTest, AbortingResultRecordsItsRouteAndEndsTheRun) {
  ControlResult aborting;
  aborting.command = Command(1.0);
  aborting.route = {{Vec3(0, 0, 5), 0.0}, {Vec3(10, 2, 5), 0.2}};
  aborting.abort_mission = "no route: the goal is enclosed";
  class AbortingController : public Controller {
   public:
    explicit AbortingController(ControlResult r) : result_(std::move(r)) {}
    ControlResult Compute(const ControlRequest&) override { return result_; }

   private:
    ControlResult result_;
  };
  const World world = MakeWorld();
  Simulation built_in(world, std::make_unique<AbortingController>(aborting));
  built_in.Step();
  Simulation handed_in(world);
  handed_in.Step(aborting);
  for (Simulation* sim : {&built_in, &handed_in}) {
    EXPECT_TRUE(sim->done());
    EXPECT_EQ(sim->time(), 0.0);  // the command was not applied
    ASSERT_TRUE(sim->routed());
    EXPECT_EQ(sim->route_csv(), "t,index,x,y,z,psi\n0,0,0,0,5,0\n0,1,10,2,5,0.2\n");
    const RunMetrics& m = sim->Finish();
    EXPECT_EQ(m.stop_reason, "aborted");
    EXPECT_EQ(m.abort_reason, "no route: the goal is enclosed");
    EXPECT_NE(sim->log().find("mission aborted: no route"), std::string::npos);
  }
}

// Results with solve figures go to solves.csv, one row per control step at its start time;
// results without (open loop, a command handed in) leave it empty and solved() false.
TEST(SimulationTest, SolveFiguresOfEachStepGoToSolvesCsv) {
  const World world = MakeWorld();
  Simulation sim(world);
  sim.Step(Command(1.0));
  EXPECT_FALSE(sim.solved());
  EXPECT_EQ(sim.solves_csv(), "t,solve_ms,iterations,failed,nominal_fallback\n");
  ControlResult solved;
  solved.command = Command(1.0);
  solved.solve = SolveEffort{12.5, 7};
  sim.Step(solved);
  ControlResult failed = solved;
  failed.solve = SolveEffort{40, 3000};
  failed.solve_failed = true;
  failed.nominal_fallback = true;
  sim.Step(failed);
  EXPECT_TRUE(sim.solved());
  EXPECT_EQ(sim.solves_csv(),
            "t,solve_ms,iterations,failed,nominal_fallback\n0.1,12.5,7,0,0\n0.2,40,3000,1,1\n");
  sim.Reset(5);
  EXPECT_FALSE(sim.solved());
}

// constraints.csv as written by the loop reads back to the constraints handed in, a turned and
// tilted shell's orientation exactly (shortest round-trip numbers) and an axis-aligned one's as
// identity.
TEST(SimulationTest, ConstraintsCsvRoundTripsAnOrientedShell) {
  const World world = MakeWorld();
  Simulation sim(world);
  ControlResult result;
  result.command = Command(1.0);
  ActiveConstraint oriented;
  oriented.obstacle = 2;
  oriented.center = Vec3(12.5, -3.25, 7.0);
  oriented.radii = Vec3(4.0, 1.5, 0.75);
  oriented.orientation = Eigen::AngleAxisd(0.7, Vec3::UnitZ()) *
                         Eigen::AngleAxisd(-0.3, Vec3(1.0, 2.0, 0.5).normalized());
  ActiveConstraint cylinder;
  cylinder.cylinder = true;
  cylinder.center = Vec3(20.0, 1.0, 6.0);
  cylinder.radii = Vec3(1.8, 2.3, 4.0);
  result.constraints = {oriented, cylinder};
  sim.Step(result);

  const auto file = testing::FreshTestDir() / "constraints.csv";
  testing::WriteFile(file, sim.constraints_csv());
  const std::vector<ConstraintStep> steps = ReadConstraints(file);
  ASSERT_EQ(steps.size(), 1u);
  ASSERT_EQ(steps[0].shells.size(), 2u);
  const ConstraintShell& a = steps[0].shells[0];
  EXPECT_EQ(a.obstacle, 2);
  EXPECT_EQ(a.shape, "ellipsoid");
  EXPECT_EQ(a.center, oriented.center);
  EXPECT_EQ(a.axes, oriented.radii);
  EXPECT_LT((a.orientation.toRotationMatrix() - oriented.orientation.toRotationMatrix())
                .cwiseAbs()
                .maxCoeff(),
            1e-15);
  const ConstraintShell& b = steps[0].shells[1];
  EXPECT_EQ(b.shape, "cylinder");
  EXPECT_EQ(b.axes, cylinder.radii);
  EXPECT_TRUE(b.orientation.toRotationMatrix().isIdentity(0.0));
}

TEST(SimulationTest, InterruptEndsTheRunAsInterrupted) {
  const World world = MakeWorld();
  Simulation sim(world);
  sim.Step(Command(1.0));
  sim.Interrupt();
  EXPECT_TRUE(sim.done());
  EXPECT_EQ(sim.Finish().stop_reason, "interrupted");
  EXPECT_FALSE(sim.metrics().completed);
}

TEST(SimulationTest, TrajectoryColumnsComeFromTheRunSchema) {
  const World world = MakeWorld();
  Simulation sim(world);
  const std::vector<std::string_view> expected = run_schema::TrajectoryColumns(false, false);
  ASSERT_EQ(sim.trajectory().columns().size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(sim.trajectory().columns()[i], expected[i]);
  }
}

// The vehicle cruises straight into a cylinder 6 m ahead: collided() turns true while the run
// goes on (callers such as the Python environments end episodes on it), before Finish().
TEST(SimulationTest, CollidedIsLiveBeforeFinish) {
  const World world = CompileWorld(
      LoadWorldString("vehicle: {initial: {z: 5, u: 1.5}}\n"
                      "mission: {duration: 20}\n"
                      "obstacles:\n"
                      "  - cylinder: {position: [6, 0, 5], radii: [1, 1], height: 10}\n",
                      "collide.yaml"));
  Simulation sim(world);
  Eigen::VectorXd cruise(3);
  cruise << 4.0, 0.0, 0.0;
  bool collided_before_done = false;
  while (!sim.done() && !collided_before_done) {
    sim.Step(cruise);
    collided_before_done = sim.collided() && !sim.done();
  }
  EXPECT_TRUE(collided_before_done);
  EXPECT_LE(sim.clearance(), 0.0);
  EXPECT_EQ(sim.Finish().collisions, 1);
}

}  // namespace
}  // namespace auvsim
