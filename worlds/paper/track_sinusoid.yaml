# Paper eq. 58: x = 15 cos(t/5), y = z = 0.3 t, x0 position (30, 15, -15). Peak reference speed
# 3.03 m/s, twice the u <= 1.55 m/s bound: the paper's 0.577 m error cannot hold.
include: tracking.base.yaml
vehicle:
  initial: {x: 30, y: 15, z: -15}
mission:
  duration: 100
  reference: {kind: sinusoid, amplitude: 15, omega: 0.2, vy: 0.3, vz: 0.3, z0: 0}
  tracking_window_start: 50
  stop_at_goal: false
expect:
  # Floor: even the x component alone, followed at the box-corner speed 1.705 m/s (y, z ignored),
  # leaves a mean |x error| >= 2.87 m (3.46 m at 1.55 m/s; L1-optimal slew-limited fit to
  # 15 cos(t/5), dynamic programming, README). Measured 5.87 m (5.34 m with MUMPS).
  max_tracking_error_m: 6.0
