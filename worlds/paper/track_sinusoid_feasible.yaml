# Feasible sinusoid: x = 15 cos(t/15), y = z = 0.1 t (<= 1.01 m/s), start 2 m off the
# reference start (15, 0, 0); error averaged after 20 s.
include: tracking.base.yaml
vehicle:
  initial: {x: 17, y: 0, z: 0, psi: 1.570796327}
mission:
  duration: 80
  reference: {kind: sinusoid, amplitude: 15, omega: 0.0666666667, vy: 0.1, vz: 0.1, z0: 0}
  tracking_window_start: 20
  stop_at_goal: false
expect:
  max_tracking_error_m: 0.5
