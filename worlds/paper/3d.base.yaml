# Shared setup of the paper's 3-D avoidance (§4.4, eq. 62, Table 4): T = 0.2 s, p = 10,
# goal [49, 40, 40], start at 1.5 m/s. Included by 3d_*.yaml.
include: [../base/remus100_underactuated.yaml, ../base/headless_outputs.yaml]
vehicle:
  # B = W: with Prestero's 7 N net buoyancy and the paper's 4.4 N thrust cap the vehicle cannot
  # hold the ~32 deg glide slope to the goal 40 m down (measured: 25 m depth after 100 s).
  coefficients: {B: 299.0}
  actuation:
    thrust: {min: 0, max: 4.4}
    rudder: {min: -0.6108652382, max: 0.6108652382}    # eq. 62
    stern: {min: -0.5235987756, max: 0.5235987756}
  initial: {x: 0, y: 0, z: 0, u: 1.5}
mission:
  duration: 120
  goal: {position: [49, 40, 40], tolerance: 1.0}
controller:
  kind: mpc
  period: 0.2
  mpc:
    model: 3d
    horizon: 10
    # The paper gives no 3-D weights: eq. 60's pattern (positions 10, angles 0.1).
    Q: [1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 10, 10, 10, 0.1, 0.1]
    R: [1e-3, 1e-3, 1e-3]
    S: [1e-6, 1e-6, 1e-6]
    input_min: [0, -0.6108652382, -0.5235987756]
    input_max: [4.4, 0.6108652382, 0.5235987756]
    # Eq. 59b extended: |w| like |v|, |q| like |r|, |theta| <= 80 deg as in eq. 55b.
    state_min: [0, -0.9, -0.9, -0.436332313, -0.436332313, -.inf, -.inf, -.inf, -1.396263402, -.inf]
    state_max: [2, 0.9, 0.9, 0.436332313, 0.436332313, .inf, .inf, .inf, 1.396263402, .inf]
    obstacle_selection: {mode: nearest, angle: 1.570796327, dir: 3.0}
    safety_margin: 0.3
    slack_penalty: 1e5
noise: {measurement_variance: 1e-5}
render: {camera: chase}
