# No route: the goal sits inside a closed ring of pillars (5 m radius, gaps of 0.1 m). The
# planner exhausts its iteration budget, the mission is aborted at t = 0 with the reason in
# run.log and metrics.json ("aborted"), the vehicle never drives. Without `expect:
# mission_aborted` this run exits 1.
include: ../paper/horizontal.base.yaml
mission:
  duration: 60
  goal: {position: [40, 0, 5], tolerance: 1.0}
  planner: {kind: rrt_star, iterations: 400}
obstacles:
  - cylinder: {position: [45, 0, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [44.83, 1.294, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [44.33, 2.5, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [43.536, 3.536, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [42.5, 4.33, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [41.294, 4.83, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [40, 5, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [38.706, 4.83, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [37.5, 4.33, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [36.464, 3.536, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [35.67, 2.5, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [35.17, 1.294, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [35, 0, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [35.17, -1.294, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [35.67, -2.5, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [36.464, -3.536, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [37.5, -4.33, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [38.706, -4.83, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [40, -5, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [41.294, -4.83, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [42.5, -4.33, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [43.536, -3.536, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [44.33, -2.5, 5], radii: [0.6, 0.6], height: 10}
  - cylinder: {position: [44.83, -1.294, 5], radii: [0.6, 0.6], height: 10}
expect:
  mission_aborted: true
