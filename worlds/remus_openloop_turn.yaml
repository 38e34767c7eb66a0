# Prestero's rudder step (docs/references.md#remus-rudder-step, thesis Figs. 8-1..8-3): +4 deg rudder at 10-40 s,
# -4 deg at 40-70 s, 3.86 N thrust, W = B, from the straight-run equilibrium.
# Bands: the model values (X / independent re-implementation agree within 0.03 deg/s and
# 0.005 m/s) widened to +-0.2 deg/s and ~+-0.012 m/s.
# Fails for: a reversed rudder sign (yaw-rate signs flip), missing added mass (turn surge drops
# to ~1.345 m/s), the xb pitfall (dives: pitch and depth bands), missing Munk/lift terms.
name: remus_openloop_turn
include: [base/remus100_underactuated.yaml, base/headless_outputs.yaml]
vehicle:
  coefficients: {B: 299.0}
  initial: {x: 0, y: 0, z: 5, u: 1.5436048877166448, phi: -0.09278888270051956}
mission:
  duration: 70
controller:
  kind: open_loop
  schedule:
    - {t: 0, inputs: [3.86, 0, 0]}
    - {t: 10, inputs: [3.86, 0.06981317007977318, 0]}
    - {t: 40, inputs: [3.86, -0.06981317007977318, 0]}
expect:
  states:
    - {variable: r, stat: mean, from: 25, to: 38, min: -0.16039, max: -0.15341}  # -9.19 .. -8.79 deg/s
    - {variable: r, stat: mean, from: 50, to: 68, min: 0.15306, max: 0.16004}    # 8.77 .. 9.17 deg/s
    - {variable: u, stat: mean, from: 25, to: 38, min: 1.360, max: 1.384}        # 1.371 / 1.375
    - {variable: v, stat: mean, from: 25, to: 38, min: 0.053, max: 0.063}        # +0.058
    - {variable: theta, stat: min, from: 10, to: 70, min: -0.35}                 # pitch within +-20 deg
    - {variable: theta, stat: max, from: 10, to: 70, max: 0.35}
    - {variable: z, stat: min, from: 0, to: 70, min: 3.0}
    - {variable: z, stat: max, from: 0, to: 70, max: 7.0}
