name: probe
motion: {path: data/mocap/131_01.bvh, frames: "0:10:2", fps: 30, joint_map: cmu}
render: {camera: perspective, size: 320x240, azimuth_deg: 45, background: procedural}
keyframes: "every:3"
solver:
  fit2d:
    angle_divisions: 8
    limits: {hip_min_deg: 230, hip_max_deg: 310}
  silhouette: {threshold: 30}
