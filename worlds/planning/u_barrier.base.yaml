# A concave barrier: a U of pillars (0.6 m radius, 1 m apart) 12 m wide and 8 m deep, opening
# towards the vehicle across the straight line to the goal. Line of sight leads into the pocket.
# Included by u_barrier*.yaml.
include: ../paper/horizontal.base.yaml
mission:
  duration: 70
  goal: {position: [40, 0, 5], tolerance: 1.0}
obstacles:
  - cylinder: {position: [26, -6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [26, -5, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [26, -4, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [26, -3, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [26, -2, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [26, -1, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [26, 0, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [26, 1, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [26, 2, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [26, 3, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [26, 4, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [26, 5, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [26, 6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [18, -6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [18, 6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [19, -6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [19, 6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, -6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [21, -6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [21, 6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [22, -6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [22, 6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [23, -6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [23, 6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [24, -6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [24, 6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [25, -6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [25, 6, 5], radii: [0.6, 0.6], height: 10}
