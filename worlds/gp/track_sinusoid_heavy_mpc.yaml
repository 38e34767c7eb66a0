# Nominal MPC on the heavier vehicle (mismatch stated in track_sinusoid_heavy.base.yaml).
include: track_sinusoid_heavy.base.yaml
