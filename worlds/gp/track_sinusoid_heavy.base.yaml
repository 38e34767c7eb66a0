# The feasible sinusoid (worlds/paper/track_sinusoid_feasible.yaml) with a 25 % heavier vehicle.
# MISMATCH: a payload section makes the plant 25 % heavier with the same trim (W, B, Ixx, Iyy,
# Izz all x1.25; added mass and drag unchanged); the MPC's dynamic inversion keeps Prestero's
# mass, so it under-commands every acceleration by about a fifth.
include: ../paper/track_sinusoid_feasible.yaml
vehicle:
  coefficients: {W: 373.75, B: 382.5, Ixx: 0.22125, Iyy: 4.3125, Izz: 4.3125}
controller:
  mpc:
    nominal_coefficients: {}   # Prestero's table: the controller does not know the payload
