# The paper's 3-D scenario c (Fig. 8c, Table 4 column c: four ellipsoids between the start and
# the goal 40 m down) with every obstacle centre moved by up to +-1 m along each axis (uniform),
# 10 layouts x 3 noise seeds = 30 runs.
#   auvsim sweep sweeps/3d_c_jitter.yaml --out sweeps/out/3d_c_jitter
world: ../worlds/paper/3d_c.yaml
seed: 3
replicates: 3
random:
  samples: 10
  draw:
    obstacles[0].ellipsoid.position[0]: {uniform: [7.5, 9.5]}
    obstacles[0].ellipsoid.position[1]: {uniform: [4, 6]}
    obstacles[0].ellipsoid.position[2]: {uniform: [4, 6]}
    obstacles[1].ellipsoid.position[0]: {uniform: [42, 44]}
    obstacles[1].ellipsoid.position[1]: {uniform: [37, 39]}
    obstacles[1].ellipsoid.position[2]: {uniform: [37, 39]}
    obstacles[2].ellipsoid.position[0]: {uniform: [31, 33]}
    obstacles[2].ellipsoid.position[1]: {uniform: [25, 27]}
    obstacles[2].ellipsoid.position[2]: {uniform: [31, 33]}
    obstacles[3].ellipsoid.position[0]: {uniform: [19, 21]}
    obstacles[3].ellipsoid.position[1]: {uniform: [11.5, 13.5]}
    obstacles[3].ellipsoid.position[2]: {uniform: [17, 19]}
