# The feasible spiral (worlds/paper/track_spiral_feasible.yaml) on a fouled hull.
# MISMATCH: biofouling — the plant's quadratic drag coefficients (Xuu, Yvv, Zww, Kpp, Mqq,
# Nrr) are 1.8x Prestero's; the MPC's tracking model and its dynamic inversion
# tau = M u' - F(nu, eta) keep Prestero's clean-hull table (controller.mpc.nominal_coefficients),
# so every commanded acceleration is short by the extra drag.
include: ../paper/track_spiral_feasible.yaml
vehicle:
  coefficients: {Xuu: -2.916, Yvv: -2358, Zww: -235.8, Kpp: -0.234, Mqq: -338.4, Nrr: -169.2}
controller:
  mpc:
    nominal_coefficients: {}   # Prestero's table: the controller believes the hull is clean
