# GP-MPC in the cross current (mismatch stated in static_c_current.base.yaml): the residual
# GP is trained in-run on 120 s of random excitation in the same current.
include: static_c_current.base.yaml
controller: {kind: gp_mpc}
