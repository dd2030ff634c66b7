# A quick subset of divisions.yaml (7 x 4 x 2 = 56 runs, ~5 min on 2 cores): Algorithm 1's angle
# divisions x Algorithm 6's foreshortening divisions on the paper's walk and dance.
#   build/silmocap sweep experiments/sweeps/divisions_quick.yaml --out results/sweeps/divisions_quick
#   scripts/plots results/sweeps/divisions_quick --out results/plots
name: divisions_quick
sequences: [experiments/paper_walk.yaml, experiments/paper_dance.yaml]
grid:
  solver.fit2d.angle_divisions: [2, 3, 4, 6, 8, 12, 16]
  solver.fit2d.foreshortening_divisions: [2, 3, 5, 10]
