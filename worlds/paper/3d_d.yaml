# Paper Fig. 8d / Table 4 column d: ellipsoid obstacles (centre, semi-axes).
include: 3d.base.yaml
obstacles:
  - ellipsoid: {position: [8.5, 5, 5], radii: [1, 1, 1]}   # Obs. 1
  - ellipsoid: {position: [43, 38, 36], radii: [1, 2, 2]}   # Obs. 2
  - ellipsoid: {position: [32, 26, 28], radii: [2, 2, 2]}   # Obs. 3
  - ellipsoid: {position: [20, 15, 17], radii: [2, 2, 3]}   # Obs. 4
expect:
  collisions: 0
  goal_reached: true
