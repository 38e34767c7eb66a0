# GP-MPC on the paper's Fig. 7c world. NO MISMATCH beyond the discretisation, the actuator
# rate limits and the 1e-5 measurement noise: the nominal model has the plant's coefficients.
include: ../paper/static_c.yaml
controller: {kind: gp_mpc}
