# The simulated user's occluded-joint tolerance (a joint is corrected when the automatic 2D
# joint is further than this fraction of its segment's length from the truth): the trade-off
# between user inputs and accuracy that the paper argues (Sec. 4). The default is 0.1.
#   build/silmocap sweep experiments/sweeps/tolerance.yaml --out results/sweeps/tolerance
name: tolerance
sequences: [experiments/paper_walk.yaml, experiments/paper_dance.yaml]
grid:
  user.occlusion_tolerance: [0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 2.0]
