# A world that fights back: the localizer's map is not the world's geometry but a log-odds map of a
# separate simulated mapping drive whose poses carry a SLAM trajectory's error (3 cm and 0.3 deg,
# correlated over 10 m: walls slightly bent, cells missing and extra), as a map made by SLAM would
# be. The run itself drives the flagship's corridor once, west to east (the mapping drive went there
# and back).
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
# icp_ransac is left out: it loses track against this map for much of the run and takes most of
# the run's time (docs/measured-notes.md); add it back with --variants.
variants: [odometry, csm, csm_linefit, csm_info]
expect:
  margin: >
    Measured on 2026-12-15 over seeds 1-5 (csm 0.0415 m / 0.230 deg, csm_linefit 0.0417 m /
    0.233 deg, csm_info 0.0405 m / 0.228 deg; none rejected a scan or got lost), bounded at the
    measurement plus 30 %. Against the fault-free figure of the same drive against the world's
    own map (seeds 1-5: csm 0.0091 m / 0.013 deg, csm_linefit 0.0083 m / 0.013 deg, csm_info
    0.0091 m / 0.013 deg) csm_linefit is 5.0 / 17.9 of it and csm_info 4.5 / 17.5, beyond the issue's 3x, because the truth is the world and the map
    itself is off by its mapping drive's error (sigma 0.03 m per axis and 0.3 deg): a localizer
    that matches the map perfectly inherits it. No variant but odometry may end a run lost.
  csm: {max_rmse_translation_m: 0.0540, max_rmse_rotation_deg: 0.299, max_ended_lost: 0}
  csm_linefit: {max_rmse_translation_m: 0.0542, max_rmse_rotation_deg: 0.303, max_ended_lost: 0}
  csm_info: {max_rmse_translation_m: 0.0527, max_rmse_rotation_deg: 0.296, max_ended_lost: 0}
