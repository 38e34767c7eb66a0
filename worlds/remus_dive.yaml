# Prestero's stern-plane step (docs/references.md#remus-stern-step, thesis Figs. 8-6..8-10): delta_s = -4 deg
# (trailing edge up, nose up) from t = 2 s, W - B = +2.26 N, 3.86 N thrust.
# Bands around the model values at 3.8 s (X / independent re-implementation: theta 18.2 /
# 18.26 deg, depth change -0.34 / -0.345 m, u 1.46 / 1.460 m/s), widened ~5x their spread.
# Fails for: a reversed stern-plane sign (pitches down), missing added mass (theta(3.8 s) ~ 25
# deg instead of 18), the xb pitfall (-188 N m nose down), wrong W - B.
name: remus_dive
include: [base/remus100_underactuated.yaml, base/headless_outputs.yaml]
vehicle:
  coefficients: {B: 296.74}
  initial: {x: 0, y: 0, z: 5, u: 1.5436048877166448, phi: -0.09278888270051956}
mission:
  duration: 10
controller:
  kind: open_loop
  schedule:
    - {t: 0, inputs: [3.86, 0, 0]}
    - {t: 2, inputs: [3.86, 0, -0.06981317007977318]}
expect:
  states:
    - {variable: theta, stat: mean, from: 0.95, to: 1.05, min: 0.0140, max: 0.0175}  # 0.90 deg
    - {variable: theta, stat: mean, from: 3.75, to: 3.85, min: 0.302, max: 0.335}    # 18.26 deg
    - {variable: q, stat: mean, from: 3.75, to: 3.85, min: 0.128, max: 0.140}        # 7.68 deg/s
    - {variable: z, stat: mean, from: 3.75, to: 3.85, min: 4.625, max: 4.685}        # 5 - 0.345 m
    - {variable: u, stat: mean, from: 3.75, to: 3.85, min: 1.450, max: 1.470}
    - {variable: theta, stat: max, from: 4, to: 10, min: 0.50}                       # keeps pitching up
