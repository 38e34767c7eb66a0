# The paper's fully actuated REMUS 100 (§3.1): generalised forces tau = [X Y Z K M N] at the CB,
# for the 6-DOF tracking MPC. Include it and override what differs.
vehicle:
  model: remus100
  actuation:
    kind: fully_actuated
    tau_min: [-50, -50, -50, -5, -20, -20]   # N, N m
    tau_max: [50, 50, 50, 5, 20, 20]
  initial: {x: 0, y: 0, z: 5}
physics:
  rate: 200
  output_rate: 20
controller:
  period: 0.1
