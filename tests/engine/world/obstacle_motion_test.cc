#include "engine/world/obstacle_motion.h"

#include <gtest/gtest.h>

namespace auvsim {
namespace {

WorldSpec OneMovingCylinder(double trigger, const std::string& stop) {
  WorldSpec spec;
  CylinderSpec c;
  c.position = Vec3(10, 0, 0);
  c.motion.velocity = Vec3(0, 0.5, 0);
  c.motion.trigger_distance = trigger;
  c.motion.stop = stop;
  spec.obstacles.push_back(c);
  return spec;
}

VehicleState At(double x) {
  VehicleState s;
  s.position = Vec3(x, 0, 0);
  return s;  // heading along +x
}

TEST(ObstacleMotion, StartsWithinTriggerDistanceAndStopsOncePassed) {
  ObstacleMotion motion(OneMovingCylinder(7.0, "passed"));
  ASSERT_TRUE(motion.any_motion());
  motion.Advance(1.0, At(0.0));  // 10 m away: waits
  EXPECT_FALSE(motion.states()[0].moving);
  EXPECT_DOUBLE_EQ(motion.states()[0].position.y(), 0.0);
  motion.Advance(1.0, At(4.0));  // 6 m away: moves
  EXPECT_TRUE(motion.states()[0].moving);
  EXPECT_DOUBLE_EQ(motion.states()[0].position.y(), 0.5);
  motion.Advance(1.0, At(11.0));  // behind the vehicle now: stops for good
  EXPECT_TRUE(motion.states()[0].finished);
  EXPECT_DOUBLE_EQ(motion.states()[0].position.y(), 0.5);
  motion.Advance(1.0, At(5.0));
  EXPECT_FALSE(motion.states()[0].moving);
}

TEST(ObstacleMotion, ZeroTriggerMovesFromTheStartAndNeverStops) {
  ObstacleMotion motion(OneMovingCylinder(0.0, "never"));
  EXPECT_TRUE(motion.states()[0].moving);
  motion.Advance(2.0, At(50.0));
  EXPECT_DOUBLE_EQ(motion.states()[0].position.y(), 1.0);
  EXPECT_FALSE(motion.states()[0].finished);
}

TEST(ObstacleMotion, StaticObstaclesNeverMove) {
  WorldSpec spec;
  spec.obstacles.push_back(EllipsoidSpec{});
  ObstacleMotion motion(spec);
  EXPECT_FALSE(motion.any_motion());
  motion.Advance(1.0, At(0.0));
  EXPECT_EQ(motion.states()[0].position, Vec3::Zero());
}

}  // namespace
}  // namespace auvsim
