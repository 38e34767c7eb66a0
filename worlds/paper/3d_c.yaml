# Paper Fig. 8c / Table 4 column c: ellipsoid obstacles (centre, semi-axes).
include: 3d.base.yaml
obstacles:
  - ellipsoid: {position: [8.5, 5, 5], radii: [1, 1, 1]}   # Obs. 1
  - ellipsoid: {position: [43, 38, 38], radii: [1, 2, 2]}   # Obs. 2
  - ellipsoid: {position: [32, 26, 32], radii: [2, 2, 2]}   # Obs. 3
  - ellipsoid: {position: [20, 12.5, 18], radii: [2, 2, 2]}   # Obs. 4
expect:
  collisions: 0
  goal_reached: true
