# GP-MPC on the paper's 3-D world ../paper/3d_c.yaml (the default world's scenario): no
# mismatch beyond discretisation, actuator rates and the 1e-5 measurement noise. The residual
# GP (u v w q r, thrust, rudder, stern -> the five velocity residuals) is trained in-run.
include: ../paper/3d_c.yaml
controller: {kind: gp_mpc}
