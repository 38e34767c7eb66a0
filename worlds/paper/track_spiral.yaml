# Paper eq. 57: spiral, x0 = [0 0 0 0 0 0 35 0 0 0 0 pi/2]. The reference moves at 2 m/s, above
# the u <= 1.55 m/s bound (eq. 55b), so the paper's 0.227 m error cannot hold: the best a
# vehicle at 1.55 m/s can do in phase is a circle of radius 7.75 m, i.e. >= 2.25 m error.
include: tracking.base.yaml
vehicle:
  initial: {x: 35, y: 0, z: 0, psi: 1.570796327}
mission:
  duration: 100
  reference: {kind: spiral, radius: 10, omega: 0.2, phase: 15, climb: 0.08, z0: 5}
  tracking_window_start: 20
  stop_at_goal: false
expect:
  # Floor: the fastest body velocity the bounds allow is the box corner |(1.55, 0.5, 0.5)| =
  # 1.705 m/s (sway/heave tilted horizontal by roll/pitch), an in-phase circle of radius
  # 1.705/0.2 = 8.52 m, >= 1.48 m error (2.25 m with surge alone). Measured 2.90 m (steady ~3.1 m:
  # the 2 s horizon settles on a ~9 m circle lagging ~0.3 rad, never sees the catch-up).
  max_tracking_error_m: 3.5
