# Fig. 7b: Obs. 2 (where the Fig. 7a paths meet) and Obs. 3.
# Paper Table 2 obstacles as vertical elliptic cylinders (radii l, h; 10 m tall, spanning
# z = 0..10 around the 5 m track depth). Paper parameters exactly (eq. 59-60, T 0.1, p 15).
include: horizontal.base.yaml
obstacles:
  - cylinder: {position: [14.0, 12.0, 5], radii: [0.5, 1.0], height: 10}   # Obs. 2
  - cylinder: {position: [39.0, 35.5, 5], radii: [1.0, 2.0], height: 10}   # Obs. 3
expect:
  collisions: 0
  goal_reached: true
