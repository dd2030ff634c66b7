# The browser test's run (tests/browser/browser_test.sh): a short, small walk, so that the pages
# are made in seconds (40 frames: fewer leave the solve's tracker no performer to follow).
name: tiny_walk
motion: {path: data/mocap/131_01.bvh, frames: "100:140:1", fps: 25}
render: {camera: orthographic, azimuth_deg: 90, background: data/backgrounds/building.jpg,
         size: 320x240, noise: 2.0, seed: 7}
keyframes: "list:0,10,20,30,39"
user: {click_noise_px: 2.0, seed: 11}
