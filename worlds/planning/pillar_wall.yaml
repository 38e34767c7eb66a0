# The pillar wall with the route planner: RRT* routes round the wall (with seed 1 past its lower
# end at y = -12.1, 47.2 m; the gap at y = 6.6 .. 12.4 is the other opening) and the MPC follows
# it (worlds/planning/README.md).
include: pillar_wall.base.yaml
mission:
  planner: {kind: rrt_star}
expect:
  collisions: 0
  goal_reached: true
