# Algorithm 1's angle divisions (2-16) x Algorithm 6's foreshortening divisions (2-10), on the
# paper's walk and dance (Sec. 3.3.2: the division counts trade 2D-fit time for accuracy).
# 15 x 9 x 2 = 270 runs; each render is shared through the render cache.
#   build/silmocap sweep experiments/sweeps/divisions.yaml --out results/sweeps/divisions
#   scripts/plots results/sweeps/divisions --out results/sweeps/divisions/plots
name: divisions
sequences: [experiments/paper_walk.yaml, experiments/paper_dance.yaml]
grid:
  solver.fit2d.angle_divisions: [2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
  solver.fit2d.foreshortening_divisions: [2, 3, 4, 5, 6, 7, 8, 9, 10]
