# Gate set: a short, cheap salsa excerpt (30 frames of 320x240 from paper_dance, every 4th
# frame over 4.8 s: the dancer stays on one spot, so the background needs a longer span).
name: gate_dance
motion: {path: data/mocap/60_01_scaled.bvh, frames: "50:170:4", fps: 25, joint_map: auto}
render: {camera: orthographic, azimuth_deg: 0, background: data/backgrounds/leuvenA.jpg,
         size: 320x240, noise: 2.0, shadow: false, seed: 7}
body: {height_m: 1.75, perturb: 0.0}
keyframes: "every:5"
user: {click_noise_px: 2.0, occlusion_tolerance: 0.1, foreshortening_threshold: 0.99, seed: 11}
