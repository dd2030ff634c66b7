# What the Taylor-style baseline's key-frame accuracy is limited by (the target is < 5 deg at
# 2 px click noise): click noise x the foreshortening rule (the user gives a direction only for
# segments foreshortened below the threshold; the lift's in-plane ratio follows it) x the
# performer's size on the image (1280x960 doubles it, i.e. halves the relative click noise).
#   build/silmocap sweep experiments/sweeps/taylor_floor.yaml --out results/sweeps/taylor_floor
name: taylor_floor
sequences: [experiments/paper_walk.yaml]
list:
  - {user.click_noise_px: 0, user.foreshortening_threshold: 0.95, solver.lift3d.in_plane_ratio: 0.95, render.size: 640x480}
  - {user.click_noise_px: 1, user.foreshortening_threshold: 0.95, solver.lift3d.in_plane_ratio: 0.95, render.size: 640x480}
  - {user.click_noise_px: 2, user.foreshortening_threshold: 0.95, solver.lift3d.in_plane_ratio: 0.95, render.size: 640x480}
  - {user.click_noise_px: 0, user.foreshortening_threshold: 0.95, solver.lift3d.in_plane_ratio: 1.0, render.size: 640x480}
  - {user.click_noise_px: 0, user.foreshortening_threshold: 0.99, solver.lift3d.in_plane_ratio: 0.99, render.size: 640x480}
  - {user.click_noise_px: 1, user.foreshortening_threshold: 0.99, solver.lift3d.in_plane_ratio: 0.99, render.size: 640x480}
  - {user.click_noise_px: 2, user.foreshortening_threshold: 0.99, solver.lift3d.in_plane_ratio: 0.99, render.size: 640x480}
  - {user.click_noise_px: 1, user.foreshortening_threshold: 0.99, solver.lift3d.in_plane_ratio: 0.99, render.size: 1280x960}
  - {user.click_noise_px: 2, user.foreshortening_threshold: 0.99, solver.lift3d.in_plane_ratio: 0.99, render.size: 1280x960}
  - {user.click_noise_px: 2, user.foreshortening_threshold: 0.95, solver.lift3d.in_plane_ratio: 0.95, render.size: 1280x960}
