# The harbour without a planner: line of sight to the goal runs into the near coaster's side
# (the collision this twin expects).
include: harbour.base.yaml
expect:
  min_collisions: 1
