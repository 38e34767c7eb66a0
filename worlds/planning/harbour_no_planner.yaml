# The harbour without a planner: line of sight to the goal runs into the near coaster's side
# (the collision this twin expects).
include: harbour.base.yaml
# 20 s: the collision is at t = 10.1 s; the rest of the run only costs CI time.
mission: {duration: 20}
expect:
  min_collisions: 1
