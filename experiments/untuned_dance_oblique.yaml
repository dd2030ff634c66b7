# A check on a clip the sequence solver was not tuned on (docs/decisions.md, 2026-12-20): the
# same CMU salsa as paper_dance but a later stretch (frames 300-420 at 25 fps, 12.0-16.8 s),
# seen obliquely (azimuth 45) through a perspective camera over another background.
name: untuned_dance_oblique
motion:
  path: data/mocap/60_01_scaled.bvh
  frames: "300:420:1"
  fps: 25
  joint_map: auto
render:
  camera: perspective
  azimuth_deg: 45
  background: data/backgrounds/aloeL.jpg
  size: 640x480
  noise: 2.0
  shadow: false
  seed: 5
body:
  height_m: 1.75
  perturb: 0.0
keyframes: "every:6"
user:
  click_noise_px: 2.0
  occlusion_tolerance: 0.1
  foreshortening_threshold: 0.99
  seed: 11
