# Shared setup of the paper's 6-DOF tracking (Liu et al. 2024, §4.1, eq. 55-56): fully actuated
# REMUS 100, body accelerations u' as MPC inputs, T = 0.1 s, p = 20. Included by track_*.yaml.
include: [../base/remus100_fully_actuated.yaml, ../base/headless_outputs.yaml]
vehicle:
  actuation:
    # Generous generalized-force limits so the paper's acceleration bounds (eq. 55a) are
    # realizable through tau = M u' - F (surge needs 31.4 kg x 4.4 m/s^2 = 138 N; sideslip at
    # |v| = 0.5 m/s costs Yvv v|v| = 330 N). This is the paper's idealized thruster vehicle.
    tau_min: [-500, -500, -500, -50, -100, -100]
    tau_max: [500, 500, 500, 50, 100, 100]
controller:
  kind: mpc
  period: 0.1
  mpc:
    model: tracking_6dof
    horizon: 20
    Q: [1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 10, 10, 10, 1e-2, 1e-2, 10]   # eq. 56
    R: [1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3]
    S: [1e-2, 1e-2, 1e-2, 1e-2, 1e-2, 1e-2]
    input_min: [0, -0.436332313, -0.436332313, -0.05, -0.5235987756, -0.5235987756]   # eq. 55a
    input_max: [4.4, 0.436332313, 0.436332313, 0.05, 0.5235987756, 0.5235987756]
    state_min: [0, -0.5, -0.5, -0.3490658504, -0.5235987756, -0.5235987756, -.inf, -.inf, -.inf, -.inf, -1.396263402, -.inf]   # eq. 55b
    state_max: [1.55, 0.5, 0.5, 0.3490658504, 0.5235987756, 0.5235987756, .inf, .inf, .inf, .inf, 1.396263402, .inf]
    # Not a paper parameter: the 12-state problem often needs more than the default 50 Ipopt
    # iterations while the plan saturates the bounds (paper-exact spiral: 64/1000 solves hit 50,
    # mean error 4.42 m; with 200: 0 failures, 2.90 m, lower p95 solve time).
    ipopt: {max_iter: 200}
noise: {measurement_variance: 1e-5}
render: {camera: chase}
