# The paper's Fig. 7c world (worlds/paper/static_c.yaml) on a fouled hull.
# MISMATCH: the plant's quadratic drag (Xuu, Yvv, Zww, Kpp, Mqq, Nrr) is 1.8x Prestero's; the
# MPC's horizontal model keeps the clean hull (controller.mpc.nominal_coefficients, with the
# horizontal worlds' neutral trim B = W = 299 N).
include: ../paper/static_c.yaml
vehicle:
  coefficients: {Xuu: -2.916, Yvv: -2358, Zww: -235.8, Kpp: -0.234, Mqq: -338.4, Nrr: -169.2}
controller:
  mpc:
    nominal_coefficients: {B: 299.0}
