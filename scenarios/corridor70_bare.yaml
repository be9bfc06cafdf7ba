# The degenerate case: the same drive in the corridor with plain walls.
description: The corridor70 drive between plain walls, where scan matching has no along-axis constraint.
world: ../worlds/corridor70_bare.yaml
seed: 1
seeds: 5
start: [1.0, 0.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[68.5, 0.0], [1.5, 0.0], [68.5, 0.0], [60.0, 0.0]]
variants: [odometry, csm]
expect:
  margin: >
    Bounds are the mean over seeds 1-5 measured on 2026-12-14 (csm 0.0867 m / 0.071 deg) plus 30 %.
  csm: {max_rmse_translation_m: 0.113, max_rmse_rotation_deg: 0.093}
