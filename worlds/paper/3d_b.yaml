# Paper Fig. 8b / Table 4 column b: ellipsoid obstacles (centre, semi-axes).
include: 3d.base.yaml
obstacles:
  - ellipsoid: {position: [14, 9.5, 9], radii: [0.5, 1, 1]}   # Obs. 1
  - ellipsoid: {position: [39, 31, 35], radii: [1, 2, 2]}   # Obs. 2
  - ellipsoid: {position: [25, 22, 22], radii: [2, 2, 3]}   # Obs. 3
expect:
  collisions: 0
  goal_reached: true
