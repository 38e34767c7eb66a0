# Showcase: the 3-D MPC crosses a 24 m freighter wreck lying across its track on a 30 m seabed.
# The straight line to the goal runs through the hull below its deck line, so the vehicle
# climbs over (or skirts) the wreck and descends to the goal on the far side.
include: ../paper/3d.base.yaml
vehicle:
  initial: {x: 0, y: 0, z: 22, u: 1.5}
environment: {seabed_depth: 30}
obstacles:
  # Keel on the seabed, hull across the track (track heading 0.685 rad + 90 deg).
  - mesh: {file: ../../assets/wreck.obj, position: [25, 20, 30], orientation: [0, 0, 2.256]}
mission:
  goal: {position: [49, 40, 26], tolerance: 1.0}
controller:
  mpc:
    obstacle_selection: {max_obstacles: 4}
expect:
  collisions: 0
  goal_reached: true
render: {camera: chase, width: 640, height: 480, fps: 30}
