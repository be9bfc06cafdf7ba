# A world that fights back (issue 12, item 6): the localizer's map is not the world's geometry but
# a log-odds map of a separate simulated mapping drive whose poses carry a SLAM trajectory's error
# (3 cm and 0.3 deg, correlated over 10 m: walls slightly bent, cells missing and extra), as a map
# made by SLAM would be. The run itself drives the flagship's corridor once, west to east (the
# mapping drive went there and back).
description: >
  corridor70 west to east against a map made by a mapping drive with SLAM-like pose error.
world: ../worlds/corridor70.yaml
seed: 1
seeds: 5
start: [1.0, 0.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[68.5, 0.0]]
map:
  source: mapping_drive
  start: [1.0, 0.1, 0.0]
  waypoints: [[68.5, 0.1], [1.5, -0.1]]
  speed_mps: 0.4
  seed: 1000
  translation_sigma_m: 0.03
  rotation_sigma_deg: 0.3
  correlation_m: 10.0
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
expect:
  margin: >
    Measured on 2026-12-15 over seeds 1-5 (csm 0.0481 m / 0.225 deg, csm_linefit 0.0480 m /
    0.224 deg, icp_ransac 0.2523 m / 0.263 deg with 1250 of 6700 scans lost per seed, csm_info
    0.0474 m / 0.223 deg), bounded at the measurement plus 30 %. Against the fault-free, the same route (a copy without people, faults and clutter), seeds 1-5: csm 0.0090 m / 0.014 deg, csm_linefit 0.0081 m / 0.013 deg, icp_ransac 0.0101 m / 0.021 deg, csm_info 0.0088 m / 0.013 deg:
    csm_linefit is 5.9 / 17 of it and csm_info 5.4 / 17, beyond the issue's 3x, because the
    truth is the world and the map itself is off by its mapping drive's error (sigma 0.03 m per
    axis and 0.3 deg): a localizer that matches the map perfectly inherits it. No variant but
    odometry may end a run lost.
  csm: {max_rmse_translation_m: 0.0626, max_rmse_rotation_deg: 0.293, max_ended_lost: 0}
  csm_linefit: {max_rmse_translation_m: 0.0624, max_rmse_rotation_deg: 0.291, max_ended_lost: 0}
  icp_ransac: {max_rmse_translation_m: 0.328, max_rmse_rotation_deg: 0.342, max_ended_lost: 0}
  csm_info: {max_rmse_translation_m: 0.0617, max_rmse_rotation_deg: 0.290, max_ended_lost: 0}
