# The pillar wall with the route planner: RRT* routes through the gap to the side and the MPC
# follows it (worlds/planning/README.md).
include: pillar_wall.base.yaml
mission:
  planner: {kind: rrt_star}
expect:
  collisions: 0
  goal_reached: true
