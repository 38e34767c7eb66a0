# The paper's claim at scale: nominal MPC vs GP-MPC on the same plant over 40 random model
# mismatches of static scenario c. Both controllers meet the same 40 plants (random samples
# are shared by every grid point), so the comparison is paired. Each plant has
#   - a steady current, each horizontal NED component uniform in [-0.212, 0.212] m/s (so
#     0-0.3 m/s from any direction);
#   - a fouled hull: each quadratic drag coefficient 1-2x Prestero's (drawn independently);
#   - a payload of 0-25 % of the dry mass at the same trim (vehicle.payload_fraction);
# while both controllers' nominal model keeps the clean, unladen hull in calm water (the GP
# learns the residual from 120 s of excitation of that plant). 80 runs; report with
#   auvsim sweep report DIR --by controller.kind
world: ../worlds/paper/static_c.yaml
seed: 40
set:
  environment.current.velocity: [0, 0, 0]  # calm in the base world: the list to index
  # The controllers' model: the clean hull (Prestero's table), whatever the plant's.
  controller.mpc.nominal_coefficients:
    {Xuu: -1.62, Yvv: -1310, Zww: -131, Kpp: -0.13, Mqq: -188, Nrr: -94}
grid:
  controller.kind: [mpc, gp_mpc]
random:
  samples: 40
  draw:
    environment.current.velocity[0]: {uniform: [-0.212, 0.212]}
    environment.current.velocity[1]: {uniform: [-0.212, 0.212]}
    vehicle.payload_fraction: {uniform: [0, 0.25]}
    vehicle.coefficients.Xuu: {uniform: [-3.24, -1.62]}
    vehicle.coefficients.Yvv: {uniform: [-2620, -1310]}
    vehicle.coefficients.Zww: {uniform: [-262, -131]}
    vehicle.coefficients.Kpp: {uniform: [-0.26, -0.13]}
    vehicle.coefficients.Mqq: {uniform: [-376, -188]}
    vehicle.coefficients.Nrr: {uniform: [-188, -94]}
