# A short open-loop turn with a Gauss-Markov current and measurement noise: fast, and the seed
# changes the trajectory. The end-to-end tests (C++ and Python) write it out with the mission
# (and whatever else) they need appended.
vehicle:
  coefficients: {B: 299}
  initial: {u: 1.5, z: 10}
environment:
  current: {velocity: [0.1, 0, 0], gauss_markov: {time_constant: 5, sigma: 0.05}}
noise: {measurement_variance: 1.0e-5, seed: 3}
controller:
  kind: open_loop
  schedule: [{t: 0, inputs: [3.86, 0.0698, 0]}]
