# Gate set: a short, cheap walk (30 frames of 320x240; the steady part of paper_walk).
name: gate_walk
motion: {path: data/mocap/131_01.bvh, frames: "100:130:1", fps: 25, joint_map: auto}
render: {camera: orthographic, azimuth_deg: 90, background: data/backgrounds/building.jpg,
         size: 320x240, noise: 2.0, shadow: false, seed: 7}
body: {height_m: 1.75, perturb: 0.0}
keyframes: "every:5"
user: {click_noise_px: 2.0, occlusion_tolerance: 0.1, foreshortening_threshold: 0.99, seed: 11}
