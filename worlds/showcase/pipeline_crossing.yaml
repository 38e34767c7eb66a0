# Showcase: the 3-D MPC crosses a 1.6 m pipeline on a 20 m seabed while holding a track 1 m off
# the bottom; the straight line to the goal runs through the pipe, so the vehicle hops over it.
include: ../paper/3d.base.yaml
vehicle:
  initial: {x: 0, y: 0, z: 18.5, u: 1.5}
environment: {seabed_depth: 20}
obstacles:
  # 40 m of pipe (the 20 m segment scaled by 2) across the track, resting on the seabed.
  - mesh: {file: ../../assets/pipeline.obj, position: [24.5, 20, 20], orientation: [0, 0, 2.256], scale: [2, 2, 2]}
mission:
  goal: {position: [49, 40, 19], tolerance: 1.0}
controller:
  mpc:
    obstacle_selection: {max_obstacles: 4}
expect:
  collisions: 0
  goal_reached: true
render: {camera: chase, width: 640, height: 480, fps: 30}
