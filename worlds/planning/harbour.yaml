# The harbour with the route planner: the route leaves the basin past the near coaster's bow,
# rounds the pier head and the far coaster's bow, and comes back down to the goal
# (worlds/planning/README.md).
include: harbour.base.yaml
mission:
  planner: {kind: rrt_star}
expect:
  collisions: 0
  goal_reached: true
