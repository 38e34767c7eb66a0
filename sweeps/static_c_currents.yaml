# The paper's static scenario c (Fig. 7c: obstacles 3, 4, 5 across the diagonal to the goal)
# under 50 random steady horizontal currents, each NED component uniform in [-0.2, 0.2] m/s
# (so up to 0.28 m/s, from any direction). The paper shows one calm-water run; this says how
# often the nominal MPC still reaches the goal without touching an obstacle.
#   auvsim sweep sweeps/static_c_currents.yaml --out sweeps/out/static_c_currents
#   auvsim sweep report sweeps/out/static_c_currents
world: ../worlds/paper/static_c.yaml
seed: 1
set:
  environment.current.velocity: [0, 0, 0]  # calm in the base world: the list to index
random:
  samples: 50
  draw:
    environment.current.velocity[0]: {uniform: [-0.2, 0.2]}
    environment.current.velocity[1]: {uniform: [-0.2, 0.2]}
