# GP-MPC on the fouled hull (mismatch stated in static_c_fouled.base.yaml).
include: static_c_fouled.base.yaml
controller: {kind: gp_mpc}
