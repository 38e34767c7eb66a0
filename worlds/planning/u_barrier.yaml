# The U barrier with the route planner: the route leaves the pocket's mouth to one side and
# rounds an arm (worlds/planning/README.md).
include: u_barrier.base.yaml
mission:
  planner: {kind: rrt_star}
expect:
  collisions: 0
  goal_reached: true
