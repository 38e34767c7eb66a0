# Outputs for batch runs and CI: plots and a small video, no per-frame PNGs.
render:
  enabled: true
  width: 320
  height: 240
  fps: 20
  camera: chase
  frames: false
  video: true
  plots: true
