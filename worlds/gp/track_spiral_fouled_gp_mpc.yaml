# GP-MPC on the fouled hull (mismatch stated in track_spiral_fouled.base.yaml): the residual GP
# is trained in-run on 120 s of random velocity/attitude targets on the same fouled plant.
include: track_spiral_fouled.base.yaml
controller: {kind: gp_mpc}
