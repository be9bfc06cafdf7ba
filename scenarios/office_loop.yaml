# One lap of the ACES-like office loop, counter-clockwise, with its four corners.
description: One lap of a 40 m x 30 m office loop whose corridors alternate between feature-rich and long straight.
world: ../worlds/office_loop.yaml
seed: 1
seeds: 5
start: [2.0, 2.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[38.0, 2.0], [38.0, 28.0], [2.0, 28.0], [2.0, 2.5]]
variants: [odometry, csm]
expect:
  margin: >
    Bounds are the mean over seeds 1-5 measured on 2026-12-14 (csm 0.0277 m / 0.107 deg) plus 30 %.
  csm: {max_rmse_translation_m: 0.036, max_rmse_rotation_deg: 0.14}
