# The paper's walking experiment (Sec. 4: 82 frames at 25 fps, 17 key frames; the paper's user
# gave 60 inputs against 290 for Taylor-style clicking). CMU 131_01 is a start/stop walk; at
# 25 fps frames 100-182 (4.0-7.3 s of the clip) are the steady walk across the capture volume
# (root speed ~20 in/s from 4.2 s, slowing after 6.5 s), found from the BVH root trajectory.
name: paper_walk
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
  perturb: 0.0
# 17 key frames spread evenly over the 82 frames (first and last included).
keyframes: "list:0,5,10,15,20,25,30,35,40,46,51,56,61,66,71,76,81"
user:
  click_noise_px: 2.0
  occlusion_tolerance: 0.1
  foreshortening_threshold: 0.95
  seed: 11
paper:
  ours: 60
  taylor: 290
