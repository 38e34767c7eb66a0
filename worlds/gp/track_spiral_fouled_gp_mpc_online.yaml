# GP-MPC on the fouled hull (mismatch stated in track_spiral_fouled.base.yaml) with the online
# update: the transitions of the run join the offline data in a sliding window of the last 300
# control steps (30 s), and the posterior is rebuilt every 20 steps (2 s) with the offline
# hyperparameters (controller.gp.online).
include: track_spiral_fouled_gp_mpc.yaml
controller:
  gp:
    online: {window: 300, every: 20}
