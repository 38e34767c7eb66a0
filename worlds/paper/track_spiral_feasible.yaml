# Feasible spiral: x = 10 cos(t/10 + 15), y = 10 sin(t/10 + 15), z = 0.04 t + 5 (1 m/s), start 2 m
# radially outside the reference start, heading along it; error averaged after 20 s.
include: tracking.base.yaml
controller:
  mpc:
    # Eq. 55a with the surge-acceleration floor mirrored (-4.4 instead of 0): with u'_min = 0 the
    # vehicle can never slow down, reaches u = 1.55 m/s and must burn the excess speed off a ~1 m/s
    # reference by weaving, banking and pitching (measured: 2.8 m mean error, 171/800 failed
    # solves near theta = +-80 deg). The tau limits are symmetric, so braking is realizable.
    input_min: [-4.4, -0.436332313, -0.436332313, -0.05, -0.5235987756, -0.5235987756]
vehicle:
  initial: {x: -9.115943, y: 7.803454, z: 5, psi: -2.278760}
mission:
  duration: 80
  reference: {kind: spiral, radius: 10, omega: 0.1, phase: 15, climb: 0.04, z0: 5}
  tracking_window_start: 20
  stop_at_goal: false
expect:
  # Measured ~0.003 m: the nominal model is the plant, the inversion exact up to the hold.
  max_tracking_error_m: 0.05
