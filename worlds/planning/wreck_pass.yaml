# The broken wreck with the route planner in 3-D (bounded climb angle): the route climbs from
# 3 m above the seabed to 6.6 m and crosses the wreck line at the bow half's break, beside the
# pass between the halves (worlds/planning/README.md). The margin is 1.5 m, not 0.5: the MPC
# keeps its hull balls out of ellipsoids that reach up to 1.5 m beyond the mesh
# (control/obstacles/mesh_ellipsoids.h, max_overhang), so a route nearer the wreck than that
# (at 0.5 m it ran beside the funnel) is one the MPC pushes off: it drifted 3 m off the route
# and replanned.
include: wreck_pass.base.yaml
mission:
  planner: {kind: rrt_star, clearance_margin: 1.5}
expect:
  collisions: 0
  goal_reached: true
