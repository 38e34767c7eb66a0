# Feasible spiral: x = 10 cos(t/10 + 15), y = 10 sin(t/10 + 15), z = 0.04 t + 5 (1 m/s), start 2 m
# radially outside the reference start, heading along it; error averaged after 20 s.
include: tracking.base.yaml
vehicle:
  initial: {x: -9.115943, y: 7.803454, z: 5, psi: -2.278760}
mission:
  duration: 80
  reference: {kind: spiral, radius: 10, omega: 0.1, phase: 15, climb: 0.04, z0: 5}
  tracking_window_start: 20
  stop_at_goal: false
expect:
  max_tracking_error_m: 0.5
