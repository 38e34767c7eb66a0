# Showcase: the horizontal-plane MPC threads a field of boulders (mesh obstacles) resting on a
# seabed 8 m deep, at 5 m depth. Each rock is decomposed into ellipsoids once; each control step
# the pieces nearest the predicted path become hull-inflated constraints.
include: ../paper/horizontal.base.yaml
environment: {seabed_depth: 8}
obstacles:
  - mesh: {file: ../../assets/rock_a.obj, position: [12, 9.5, 8], scale: [1.5, 1.5, 2.2]}
  - mesh: {file: ../../assets/rock_b.obj, position: [17, 20, 8], scale: [2, 2, 2]}
  - mesh: {file: ../../assets/rock_c.obj, position: [24, 19, 8], orientation: [0, 0, 0.8], scale: [1.2, 1.2, 2.4]}
  - mesh: {file: ../../assets/rock_a.obj, position: [31, 14, 8], orientation: [0, 0, 1.9], scale: [1.3, 1.3, 2.2]}
  - mesh: {file: ../../assets/rock_b.obj, position: [36, 29, 8], scale: [1.6, 1.6, 2]}
  - mesh: {file: ../../assets/rock_c.obj, position: [43.5, 26, 8], orientation: [0, 0, 2.6], scale: [1, 1, 2.6]}
controller:
  mpc:
    obstacle_selection: {max_obstacles: 4}   # mesh pieces constrained per step
expect:
  collisions: 0
  goal_reached: true
render: {camera: top, width: 640, height: 480, fps: 30}
