# One lap of the ACES-like office loop, counter-clockwise, with its four corners.
description: One lap of a 40 m x 30 m office loop whose corridors alternate between feature-rich and long straight.
world: ../worlds/office_loop.yaml
seed: 1
seeds: 5
start: [2.0, 2.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[38.0, 2.0], [38.0, 28.0], [2.0, 28.0], [2.0, 2.5]]
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
expect:
  margin: >
    Per-variant bounds are the mean over seeds 1-5 measured on 2026-12-15 plus 30 %
    (csm 0.0071 m / 0.012 deg, csm_linefit 0.0070 m / 0.011 deg, icp_ransac 0.0073 m / 0.012 deg, csm_info 0.0067 m / 0.011 deg).
  csm: {max_rmse_translation_m: 0.00919, max_rmse_rotation_deg: 0.015}
  csm_linefit: {max_rmse_translation_m: 0.00906, max_rmse_rotation_deg: 0.014}
  icp_ransac: {max_rmse_translation_m: 0.00955, max_rmse_rotation_deg: 0.0161}
  csm_info: {max_rmse_translation_m: 0.00871, max_rmse_rotation_deg: 0.0145}
