# The quick-start world: the paper's 3-D avoidance scenario c (§4.4, Table 4) — four ellipsoids
# between the start and the goal 40 m down — rendered from a chase camera with frames, video
# and plots.
include: paper/3d_c.yaml
name: default
render:
  width: 640
  height: 480
  fps: 30
  camera: chase
  frames: true
  video: true
  plots: true
