#include "engine/sim/simulation.h"

#include <gtest/gtest.h>

#include "engine/spec/load_world.h"
#include "engine/world/world.h"

namespace auvsim {
namespace {

// The vehicle cruises straight into a cylinder 6 m ahead: collided() turns true while the run
// goes on (callers such as the Python environments end episodes on it), before Finish().
TEST(Simulation, CollidedIsLiveBeforeFinish) {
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
