# The degenerate case: the same drive in the corridor with plain walls.
description: The corridor70 drive between plain walls, where scan matching has no along-axis constraint.
world: ../worlds/corridor70_bare.yaml
seed: 1
seeds: 5
start: [1.0, 0.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[68.5, 0.0], [1.5, 0.0], [68.5, 0.0], [60.0, 0.0]]
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
expect:
  margin: >
    Per-variant bounds are the mean over seeds 1-5 measured on 2026-12-15 plus 30 %
    (csm 0.0220 m / 0.006 deg, csm_linefit 0.0222 m / 0.005 deg, icp_ransac 0.0223 m / 0.006 deg, csm_info 0.0222 m / 0.005 deg).
  csm: {max_rmse_translation_m: 0.0286, max_rmse_rotation_deg: 0.00766}
  csm_linefit: {max_rmse_translation_m: 0.0288, max_rmse_rotation_deg: 0.00688}
  icp_ransac: {max_rmse_translation_m: 0.029, max_rmse_rotation_deg: 0.00838}
  csm_info: {max_rmse_translation_m: 0.0288, max_rmse_rotation_deg: 0.00624}
