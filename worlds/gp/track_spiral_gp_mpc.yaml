# GP-MPC on the paper's world ../paper/track_spiral.yaml: no mismatch beyond the discrete-time hold,
# the actuator clamps and the 1e-5 measurement noise. The residual GP (velocities and the six
# acceleration inputs -> six velocity residuals) is trained in-run.
include: ../paper/track_spiral.yaml
controller: {kind: gp_mpc}
