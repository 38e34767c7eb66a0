# Fig. 7a: avoiding Obs. 1.
# Paper Table 2 obstacles as vertical elliptic cylinders (radii l, h; 10 m tall, spanning
# z = 0..10 around the 5 m track depth). Paper parameters exactly (eq. 59-60, T 0.1, p 15).
include: horizontal.base.yaml
obstacles:
  - cylinder: {position: [17.0, 16.0, 5], radii: [0.5, 1.0], height: 10}   # Obs. 1
expect:
  collisions: 0
  goal_reached: true
