# Showcase: drifting boulders (moving mesh obstacles). Like the paper's situation 1 (Table 3),
# each rock starts moving across the track when the vehicle comes within 7 m
# (motion.trigger_distance) and stops once the vehicle has passed it.
include: ../paper/horizontal.base.yaml
vehicle:
  actuation:
    rudder: {min: -0.6108652382, max: 0.6108652382}
obstacles:
  - mesh: {file: ../../assets/rock_b.obj, position: [14, 12, 6.5], scale: [1.2, 1.2, 1.4], motion: {velocity: [0, 0.5, 0], trigger_distance: 7.0, stop: passed}}
  - mesh: {file: ../../assets/rock_a.obj, position: [25, 25, 6.5], orientation: [0, 0, 0.7], scale: [1, 1, 1.8], motion: {velocity: [-0.5, 0.5, 0], trigger_distance: 7.0, stop: passed}}
  - mesh: {file: ../../assets/rock_c.obj, position: [39, 35.5, 6.5], scale: [0.8, 0.8, 2], motion: {velocity: [-0.5, 0.5, 0], trigger_distance: 7.0, stop: passed}}
controller:
  mpc:
    input_min: [0, -0.6108652382]
    input_max: [4.4, 0.6108652382]
    obstacle_selection: {max_obstacles: 4}
expect:
  collisions: 0
  goal_reached: true
render: {camera: top, width: 640, height: 480, fps: 30}
