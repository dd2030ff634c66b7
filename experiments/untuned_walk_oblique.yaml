# A check on a view the sequence solver was not tuned on (docs/decisions.md, 2026-12-20): the
# CMU walk of paper_walk seen from three quarters (azimuth 135: the walker comes toward the
# camera at an angle) through a perspective camera over another background, with the body's
# proportions perturbed by up to 10%.
name: untuned_walk_oblique
motion:
  path: data/mocap/131_01.bvh
  frames: "100:182:1"
  fps: 25
  joint_map: auto
render:
  camera: perspective
  azimuth_deg: 135
  background: data/backgrounds/aloeL.jpg
  size: 640x480
  noise: 2.0
  shadow: false
  seed: 9
body:
  height_m: 1.75
  perturb: 0.1
keyframes: "every:5"
user:
  click_noise_px: 2.0
  occlusion_tolerance: 0.1
  foreshortening_threshold: 0.99
  seed: 11
