# The broken wreck without a planner: line of sight to the goal runs at the stern half, 3 m
# above the seabed; pressed down by the wreck's ellipsoid pieces (the MPC has no seabed
# constraint), the vehicle grounds on the seabed at the wreck's foot (x = 17, t = 14.4 s): the
# collision this twin expects.
include: wreck_pass.base.yaml
# 20 s: the collision is at t = 14.4 s; the rest of the run only costs CI time.
mission: {duration: 20}
expect:
  min_collisions: 1
