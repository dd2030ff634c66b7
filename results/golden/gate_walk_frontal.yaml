# Gate set: the walk of paper_walk seen from the front through a perspective camera (82 frames of
# 640x480), the body's proportions perturbed by up to 10% (experiments/untuned_walk_oblique.yaml
# at azimuth 0): the sequence solver must tell that the walker faces the camera, a front/back choice
# the silhouette alone leaves open. Here it is the feet moving down the image that tell
# (OrientationInferenceOptions::approach_*): without that cue this clip is read facing away on
# every frame (orientation 0.00, ours_auto 52.8 deg).
name: gate_walk_frontal
motion: {path: data/mocap/131_01.bvh, frames: "100:182:1", fps: 25, joint_map: auto}
render: {camera: perspective, azimuth_deg: 0, background: data/backgrounds/aloeL.jpg,
         size: 640x480, noise: 2.0, shadow: false, seed: 9}
body: {height_m: 1.75, perturb: 0.1}
keyframes: "every:5"
user: {click_noise_px: 2.0, occlusion_tolerance: 0.1, foreshortening_threshold: 0.99, seed: 11}
