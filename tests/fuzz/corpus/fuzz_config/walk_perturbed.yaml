# Variant of paper_walk: the rendered body differs from the Table 1 model the solver assumes.
name: walk_perturbed
motion:
  path: data/mocap/131_01.bvh
  frames: "100:182:1"
  fps: 25
  joint_map: auto
render:
  camera: orthographic
  azimuth_deg: 90       # the walk crosses the image (profile view, as in the paper's Fig. 9)
  background: data/backgrounds/building.jpg
  size: 640x480
  noise: 2.0
  shadow: false
  seed: 7
body:
  height_m: 1.75
  perturb: 0.1          # true body proportions off by up to 10%; the solver assumes Table 1
# 17 key frames spread evenly over the 82 frames (first and last included).
keyframes: "list:0,5,10,15,20,25,30,35,40,46,51,56,61,66,71,76,81"
user:
  click_noise_px: 2.0
  occlusion_tolerance: 0.1
  foreshortening_threshold: 0.95
  seed: 11
