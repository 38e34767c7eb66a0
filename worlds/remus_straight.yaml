# Prestero's straight run at 1500 RPM (docs/references.md#remus-steady): 3.86 N thrust, W = B, no fins.
# Starts exactly at the equilibrium u = sqrt(Xprop / -Xuu) = 1.5436 m/s,
# phi = asin(Kprop / (zg W)) = -5.316 deg (17 digits, so the start is the double-precision
# equilibrium). The open-loop vehicle is unstable in sway-yaw (+0.85 /s): rounding-level
# seeds reach ~1e-3 after ~30 s, so the checks end at 20 s.
# Fails for: wrong axial drag or thrust (u band), no or wrong-signed propeller torque (phi band),
# the xb pitfall (-188 N m nose down: theta/z bands), W != B (z band).
name: remus_straight
include: [base/remus100_underactuated.yaml, base/headless_outputs.yaml]
vehicle:
  coefficients: {B: 299.0}
  initial: {x: 0, y: 0, z: 5, u: 1.5436048877166448, phi: -0.09278888270051956}
mission:
  duration: 25
controller:
  kind: open_loop
  schedule:
    - {t: 0, inputs: [3.86, 0, 0]}
expect:
  states:
    - {variable: u, stat: mean, from: 5, to: 20, min: 1.540, max: 1.547}
    - {variable: phi, stat: mean, from: 5, to: 20, min: -0.0960, max: -0.0896}  # -5.5 .. -5.13 deg
    - {variable: theta, stat: min, from: 0, to: 20, min: -0.0035}               # +-0.2 deg
    - {variable: theta, stat: max, from: 0, to: 20, max: 0.0035}
    - {variable: r, stat: min, from: 0, to: 20, min: -0.002}                    # +-0.11 deg/s
    - {variable: r, stat: max, from: 0, to: 20, max: 0.002}
    - {variable: z, stat: min, from: 0, to: 20, min: 4.99}
    - {variable: z, stat: max, from: 0, to: 20, max: 5.01}
    - {variable: x, stat: final, from: 0, to: 20, min: 30.7, max: 31.0}         # 20 s x 1.5436
