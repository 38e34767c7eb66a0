# A wall of pillars across the track 20 m ahead, 0.6 m radius, 1 m apart (0.2 m gaps, no way
# through for a 0.19 m hull with any margin), with one 5.8 m gap to the side (y = 6.6 .. 12.4).
# The straight line to the goal runs into the wall. Included by pillar_wall*.yaml.
include: ../paper/horizontal.base.yaml
mission:
  duration: 60
  goal: {position: [40, 0, 5], tolerance: 1.0}
obstacles:
  - cylinder: {position: [20, -10, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, -9, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, -8, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, -7, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, -6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, -5, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, -4, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, -3, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, -2, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, -1, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 0, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 1, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 2, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 3, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 4, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 5, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 6, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 13, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 14, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 15, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 16, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 17, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 18, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 19, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [20, 20, 5], radii: [0.6, 0.6], height: 10}
