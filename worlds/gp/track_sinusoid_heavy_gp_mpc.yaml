# GP-MPC on the heavier vehicle (mismatch stated in track_sinusoid_heavy.base.yaml): the
# residual GP is trained in-run on 120 s of random excitation of the same heavy plant.
include: track_sinusoid_heavy.base.yaml
controller: {kind: gp_mpc}
