# A wreck broken in two on a 30 m seabed (assets/wreck_stern.obj and wreck_bow.obj, the halves
# of assets/wreck.obj scaled 1.5: each 18 m long, 9 m beam, 4.8 m from keel to deck, the stern
# half's bridge and funnel 8.7 and 9.9 m high). The halves lie in line across the track with a
# 6 m pass between their breaks (y = 3 .. 9); the straight line to the goal, 3 m above the
# seabed, runs into the stern half beside its funnel. Included by wreck_pass*.yaml.
include: ../paper/3d.base.yaml
vehicle:
  initial: {x: 0, y: 0, z: 27, u: 1.5}
environment: {seabed_depth: 30}
mission:
  duration: 60
  goal: {position: [45, 0, 27], tolerance: 1.0}
obstacles:
  # Keels on the seabed, hulls along y (yaw 90 deg): the stern half from its break at y = 3
  # aft to y = -15, the bow half from its break at y = 9 forward to y = 27.
  - mesh: {file: ../../assets/wreck_stern.obj, position: [22, 3, 30], orientation: [0, 0, 1.5707963268], scale: [1.5, 1.5, 1.5]}
  - mesh: {file: ../../assets/wreck_bow.obj, position: [22, 9, 30], orientation: [0, 0, 1.5707963268], scale: [1.5, 1.5, 1.5]}
controller:
  mpc:
    obstacle_selection: {max_obstacles: 4}
