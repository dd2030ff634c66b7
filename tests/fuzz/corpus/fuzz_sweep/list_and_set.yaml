name: probe
sequences: [experiments/paper_walk.yaml]
set: {render.noise: 1}
grid:
  solver.fit2d.refine_passes: [0, 2]
list:
  - {user.click_noise_px: 1, render.seed: 3}
  - {user.click_noise_px: 3}
