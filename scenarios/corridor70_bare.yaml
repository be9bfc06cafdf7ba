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
    Per-variant bounds are the mean over seeds 1-5 measured on 2026-12-14 plus 30 %
    (csm 0.0867 m / 0.071 deg, csm_linefit 0.0741 m / 0.045 deg, icp_ransac 0.0216 m / 0.007 deg, csm_info 0.0472 m / 0.036 deg).
  csm: {max_rmse_translation_m: 0.113, max_rmse_rotation_deg: 0.0928}
  csm_linefit: {max_rmse_translation_m: 0.0964, max_rmse_rotation_deg: 0.0586}
  icp_ransac: {max_rmse_translation_m: 0.028, max_rmse_rotation_deg: 0.00902}
  csm_info: {max_rmse_translation_m: 0.0613, max_rmse_rotation_deg: 0.0466}
