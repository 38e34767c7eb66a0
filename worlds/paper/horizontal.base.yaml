# Shared setup of the paper's horizontal-plane avoidance (Liu et al. 2024, §4.2, eq. 59-60).
# Included by static_*.yaml and dynamic_*.yaml (files ending in .base.yaml are not run alone).
include: [../base/remus100_underactuated.yaml, ../base/headless_outputs.yaml]
vehicle:
  # B = W: the horizontal model has no heave/pitch, so the vehicle is trimmed neutrally buoyant
  # (Prestero's default B = 306 N would need a constant stern-plane trim); the stern planes
  # hold the depth with control/depth_autopilot.h.
  coefficients: {B: 299.0}
  actuation:
    thrust: {min: 0, max: 4.4}
    # The paper's +-30 deg rudder (eq. 59a); Prestero's fins are limited to 13.6 deg.
    rudder: {min: -0.5235987756, max: 0.5235987756}
  initial: {x: 0, y: 0, z: 5, psi: 0, u: 1.5}   # x0 = [1.5, 0, 0, 0, 0, 0], 5 m deep
mission:
  duration: 90
  goal: {position: [49, 40, 5], tolerance: 1.0}   # y_ref = [49, 40] at the start depth
controller:
  kind: mpc
  period: 0.1          # T
  mpc:
    model: horizontal
    horizon: 15        # p
    Q: [1e-6, 1e-6, 1e-6, 10, 10, 0.1]     # eq. 60
    R: [1e-3, 1e-3]
    S: [1e-6, 1e-6]
    input_min: [0, -0.5235987756]       # eq. 59a
    input_max: [4.4, 0.5235987756]
    state_min: [0, -0.9, -0.436332313, -.inf, -.inf, -.inf]   # eq. 59b
    state_max: [2, 0.9, 0.436332313, .inf, .inf, .inf]
    obstacle_selection: {mode: nearest, angle: 1.570796327, dir: 3.0}
    safety_margin: 0.3
    slack_penalty: 1e5
noise: {measurement_variance: 1e-5}
render: {camera: top}
