# Nominal MPC on the fouled hull (mismatch stated in track_spiral_fouled.base.yaml).
include: track_spiral_fouled.base.yaml
