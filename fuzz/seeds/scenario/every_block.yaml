# A scenario with one of each block (fuzz seed).
description: every block once
world: ../worlds/corridor70_bare.yaml
seed: 3
seeds: 2
start: [1.0, 0.0, 0.0]
localizer_start: known
max_duration_s: 60
route:
  speed_mps: 0.4
  waypoints: [[10.0, 0.0], [2.0, 0.0]]
kidnap:
  - {at_s: 5.0, pose: [6.0, 0.0, 0.0], resume_waypoint: 1}
robot:
  lidar: {range_max_m: 20.0, rate_hz: 25, range_sigma_m: 0.012, fov_deg: 270, resolution_deg: 0.5}
localizer:
  map_resolution_m: 0.05
  csm: {linear_window_m: 0.3, angular_window_deg: 6}
  recovery: {enabled: true, history_scans: 5, every_scans: 5, check_every_scans: 0}
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
expect:
  margin: a seed
  csm: {max_rmse_translation_m: 0.1, max_rmse_rotation_deg: 1.0}
  ratios:
    - {variant: csm_linefit, over: csm, max_translation: 1.5, max_rotation: 1.5}
