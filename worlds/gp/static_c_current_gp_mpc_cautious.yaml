# Cautious GP-MPC in the cross current (mismatch stated in static_c_current.base.yaml): the GP's
# variance is propagated along the plan and every obstacle grows by 2 predicted position
# standard deviations per stage (controller.gp.tightening_sigmas).
include: static_c_current_gp_mpc.yaml
controller:
  gp: {tightening_sigmas: 2.0}
