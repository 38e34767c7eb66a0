# A harbour: a pier (assets/quay.obj, 30 m x 3 m, from the 10 m seabed to 1 m above the water)
# runs out from the shore across the track to its head at y = 5, with a coaster moored on each
# side (assets/moored_hull.obj, 20 m x 5 m, 4.5 m draft, 0.5 m off the quay face). The vehicle
# starts in the basin on the near side at 3 m depth; the near coaster (y = -12 .. 8) lies across
# the straight line to the goal in the next basin, the far coaster (y = -5 .. 15) sticks out past
# the pier head, and the pier runs on past the sampling box (y = -20) towards the shore, so the
# one way round is past both bows. Included by harbour*.yaml.
include: ../paper/horizontal.base.yaml
vehicle:
  initial: {x: 0, y: 0, z: 3, psi: 0, u: 1.5}
environment: {seabed_depth: 10}
mission:
  duration: 60
  goal: {position: [40, 0, 3], tolerance: 1.0}
obstacles:
  # The pier along y (yaw 90 deg), face towards the start at x = 20.5, head at y = 5.
  - mesh: {file: ../../assets/quay.obj, position: [22, -10, 10], orientation: [0, 0, 1.5707963268]}
  # The near coaster alongside the face at x = 20.5, bow towards the pier head.
  - mesh: {file: ../../assets/moored_hull.obj, position: [17.5, -2, 4.5], orientation: [0, 0, 1.5707963268]}
  # The far coaster alongside the face at x = 23.5, bow past the pier head.
  - mesh: {file: ../../assets/moored_hull.obj, position: [26.5, 5, 4.5], orientation: [0, 0, 1.5707963268]}
