# The pillar wall without a planner: the MPC steers by line of sight to the goal, sees 2.3 m
# ahead and runs into the wall (the collision this twin expects).
include: pillar_wall.base.yaml
expect:
  min_collisions: 1
