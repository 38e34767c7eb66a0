# Nominal MPC in the cross current (mismatch stated in static_c_current.base.yaml).
include: static_c_current.base.yaml
controller: {kind: mpc}
