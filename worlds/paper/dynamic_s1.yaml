# Paper §4.3 situation 1 (Table 3): Obs. 3, 4, 5 start moving when the vehicle comes within
# esp = 7 m (motion.trigger_distance) and stop once it has passed; dir = 3.1 m; rudder +-35 deg
# (eq. 61).
include: horizontal.base.yaml
vehicle:
  actuation:
    rudder: {min: -0.6108652382, max: 0.6108652382}
obstacles:
  - cylinder: {position: [39.0, 35.5, 5], radii: [1.0, 2.0], height: 10, motion: {velocity: [-0.5, 0.5, 0], trigger_distance: 7.0, stop: passed}}   # Obs. 3
  - cylinder: {position: [14.0, 12.0, 5], radii: [1.0, 2.0], height: 10, motion: {velocity: [0, 0.5, 0], trigger_distance: 7.0, stop: passed}}   # Obs. 4
  - cylinder: {position: [25.0, 25.0, 5], radii: [1.0, 2.0], height: 10, motion: {velocity: [-0.5, 0.5, 0], trigger_distance: 7.0, stop: passed}}   # Obs. 5
controller:
  mpc:
    input_min: [0, -0.6108652382]
    input_max: [4.4, 0.6108652382]
    obstacle_selection: {dir: 3.1}
expect:
  collisions: 0
  goal_reached: true
