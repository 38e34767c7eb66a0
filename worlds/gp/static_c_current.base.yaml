# The paper's Fig. 7c world (worlds/paper/static_c.yaml) in a steady cross current.
# MISMATCH: a 0.25 m/s current [0.16, -0.19, 0] m/s NED, perpendicular to the start-goal line
# and pushing the vehicle towards Obs. 3/5's side, acts on the plant (environment.current);
# the MPC's nominal horizontal model assumes still water.
include: ../paper/static_c.yaml
environment:
  current: {velocity: [0.16, -0.19, 0]}
