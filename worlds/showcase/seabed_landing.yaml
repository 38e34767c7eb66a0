# Showcase: the 3-D MPC descends 8 m to a goal 0.1 m above a 10 m seabed. The goal's depth is
# closer to the bottom than the hull reaches (its radius 0.096 m, and the nose dips when pitched
# down), so the MPC's seabed half-space (both hull axis ends at least radius + safety_margin 0.3 m
# above the seabed) decides how close it comes: within the goal tolerance, not into the seabed.
include: ../paper/3d.base.yaml
vehicle:
  initial: {x: 0, y: 0, z: 2, u: 1.5}
environment: {seabed_depth: 10}
mission:
  duration: 40
  goal: {position: [40, 0, 9.9], tolerance: 1.0}
expect:
  collisions: 0
  goal_reached: true
  # The constraint holds the hull 0.3 m off the seabed, less what the unmodelled dynamics take.
  min_clearance_m: 0.25
render: {camera: chase, width: 640, height: 480, fps: 30}
