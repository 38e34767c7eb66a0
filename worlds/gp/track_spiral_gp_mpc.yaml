# GP-MPC on the paper's world ../paper/track_spiral.yaml: no mismatch beyond the discrete-time hold,
# the actuator clamps and the 1e-5 measurement noise. The residual GP (velocities and the six
# acceleration inputs -> six velocity residuals) is trained in-run.
include: ../paper/track_spiral.yaml
controller: {kind: gp_mpc}
expect:
  # Not the paper world's 3.5 m: GP-MPC measured 3.66 m here against the nominal MPC's 2.90 m.
  # The learned residual makes the hard-bounded problem infeasible at the speed bound (u' >= 0,
  # no braking), so most steps run on the nominal fallback (see README.md); this bound guards
  # that result against regressions, it does not claim GP-MPC meets the paper world's bound.
  max_tracking_error_m: 4.4
