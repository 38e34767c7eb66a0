# GP-MPC on the paper's §4.3 situation 1 (moving obstacles). NO MISMATCH beyond the
# discretisation, the actuator rate limits and the 1e-5 measurement noise.
include: ../paper/dynamic_s1.yaml
controller: {kind: gp_mpc}
