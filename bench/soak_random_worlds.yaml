# Soak of the closed loop, also a fuzzer of it: 200 random worlds around the paper's static_c,
# drawn only inside what the loader accepts (random primitive and mesh obstacles, currents with
# and without Gauss-Markov gusts, initial states, controller kinds and horizons). Every run must
# complete or fail with its reason in metrics.json / run.log: no crash, hang or non-finite state.
#   auvsim sweep bench/soak_random_worlds.yaml --out /tmp/soak && auvsim sweep status /tmp/soak
# (an ASan build's auvsim also reports any memory error). CI runs 20 of them
# (tests/app/soak_sweep_test.py: samples 20, MPC only, so it stays within a minute).
world: ../worlds/paper/static_c.yaml
seed: 2026
set:
  mission.duration: 6
  environment.current.velocity: [0, 0, 0]
random:
  samples: 200
  draw:
    obstacles[0].cylinder.position[0]: {uniform: [3, 45]}
    obstacles[0].cylinder.position[1]: {uniform: [3, 45]}
    obstacles[1].cylinder.position[0]: {uniform: [3, 45]}
    obstacles[1].cylinder.position[1]: {uniform: [3, 45]}
    obstacles[2].cylinder.radii[0]: {uniform: [0.3, 3]}
    obstacles[2].cylinder.radii[1]: {uniform: [0.3, 3]}
    obstacles[3]:
      choice:
        - {mesh: {file: ../../assets/rock_a.obj, position: [9, 7, 5]}}
        - {mesh: {file: ../../assets/rock_b.obj, position: [12, 4, 6], scale: [1.5, 1.5, 2]}}
        - {ellipsoid: {position: [8, 9, 5], radii: [1, 2, 1.5]}}
        - {cylinder: {position: [6, 6, 5], radii: [0.5, 0.8], height: 10}}
        - {ellipsoid: {position: [30, 2, 5], radii: [1, 1, 1], motion: {velocity: [0, 0.5, 0]}}}
    environment.current.velocity[0]: {uniform: [-0.5, 0.5]}
    environment.current.velocity[1]: {normal: {mean: 0, std: 0.2, min: -0.6, max: 0.6}}
    environment.current.gauss_markov:
      choice: [{time_constant: 0, sigma: 0}, {time_constant: 5, sigma: 0.05}]
    vehicle.initial.x: {uniform: [-5, 5]}
    vehicle.initial.y: {uniform: [-5, 5]}
    vehicle.initial.psi: {uniform: [-3.14, 3.14]}
    vehicle.initial.u: {uniform: [0, 2.5]}
    vehicle.initial.v: {uniform: [-0.5, 0.5]}
    vehicle.initial.r: {uniform: [-0.3, 0.3]}
    controller.mpc.horizon: {choice: [3, 8, 15, 25]}
    controller.kind: {choice: [mpc, gp_mpc]}
