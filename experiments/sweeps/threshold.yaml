# Silhouette threshold (background difference, 8-bit levels) x sensor noise (sigma, levels):
# how robust is the silhouette (Sec. 3.2) and everything after it to camera noise?
#   build/silmocap sweep experiments/sweeps/threshold.yaml --out results/sweeps/threshold
name: threshold
sequences: [experiments/paper_walk.yaml, experiments/paper_dance.yaml]
grid:
  solver.silhouette.threshold: [10, 15, 20, 30, 40, 60]
  render.noise: [0, 2, 4, 8, 16]
