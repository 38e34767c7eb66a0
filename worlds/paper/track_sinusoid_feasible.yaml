# Feasible sinusoid: x = 15 cos(t/15), y = z = 0.1 t (<= 1.01 m/s), start 2 m off the
# reference start (15, 0, 0); error averaged after 20 s.
include: tracking.base.yaml
controller:
  mpc:
    # Eq. 55a with the surge-acceleration floor mirrored (-4.4 instead of 0): with u'_min = 0 the
    # vehicle can never slow down, reaches u = 1.55 m/s and must burn the excess speed off a ~1 m/s
    # reference by weaving, banking and pitching (measured: 2.8 m mean error, 171/800 failed
    # solves near theta = +-80 deg). The tau limits are symmetric, so braking is realizable.
    input_min: [-4.4, -0.436332313, -0.436332313, -0.05, -0.5235987756, -0.5235987756]
vehicle:
  initial: {x: 17, y: 0, z: 0, psi: 1.570796327}
mission:
  duration: 80
  reference: {kind: sinusoid, amplitude: 15, omega: 0.0666666667, vy: 0.1, vz: 0.1, z0: 0}
  tracking_window_start: 20
  stop_at_goal: false
expect:
  # Measured ~0.003 m: the nominal model is the plant, the inversion exact up to the hold.
  max_tracking_error_m: 0.05
