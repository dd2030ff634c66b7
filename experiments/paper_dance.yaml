# The paper's dance experiment (Sec. 4: 200 frames, 33 key frames; the paper's user gave 59
# inputs against 506 for Taylor-style clicking). 60_01_scaled is the CMU salsa clip (18.7 s at
# 120 fps); the couple dances from ~1.5 s on, so at 25 fps frames 50-250 (2.0-10.0 s) are
# continuous dancing (root moves back and forth within ~1 m, hips dip at 5.5-8 s).
name: paper_dance
motion:
  path: data/mocap/60_01_scaled.bvh
  frames: "50:250:1"
  fps: 25
  joint_map: auto
render:
  camera: orthographic
  azimuth_deg: 0
  background: data/backgrounds/leuvenA.jpg
  size: 640x480
  noise: 2.0
  shadow: false
  seed: 7
body:
  height_m: 1.75
  perturb: 0.0
# 33 key frames spread evenly over the 200 frames (first and last included).
keyframes: "list:0,6,12,19,25,31,37,44,50,56,62,68,75,81,87,93,100,106,112,118,124,131,137,143,149,155,162,168,174,180,187,193,199"
user:
  click_noise_px: 2.0
  occlusion_tolerance: 0.1
  foreshortening_threshold: 0.99
  seed: 11
paper:
  ours: 59
  taylor: 506
