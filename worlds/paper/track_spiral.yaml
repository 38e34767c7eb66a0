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
  max_tracking_error_m: 6.0   # >= 2.25 m by the speed bound; see README
