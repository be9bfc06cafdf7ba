# A world that fights back: the flagship corridor driven there and back while people walk it both
# ways and cross it from two rooms. They are dynamic bodies the lidar sees and the map does not; the
# robot waits while one stands in its way, and a person waits a moment for the robot before walking
# on.
description: >
  corridor70 there and back with five pedestrians: two walking its length in either lane, a
  slow one, and two crossing it between the rooms and the far wall.
world: ../worlds/corridor70.yaml
seed: 1
seeds: 5
start: [1.0, 0.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[68.5, 0.0], [1.5, 0.0]]
people:
  - {from: [3.0, 0.55], to: [67.0, 0.55], speed_mps: 1.2}
  - {from: [66.0, -0.55], to: [4.0, -0.55], speed_mps: 1.0, start_s: 5.0}
  - {from: [22.0, 0.5], to: [50.0, 0.5], speed_mps: 0.6, start_s: 10.0, pause_s: 4.0}
  - {from: [19.7, -2.0], to: [19.7, 0.7], speed_mps: 1.0, start_s: 15.0, pause_s: 6.0}
  - {from: [31.2, 2.5], to: [31.2, -0.7], speed_mps: 1.0, start_s: 30.0, pause_s: 8.0}
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
expect:
  margin: >
    Measured on 2026-12-15 over seeds 1-5 (csm 0.0103 m / 0.020 deg, csm_linefit 0.0089 m /
    0.020 deg, icp_ransac 0.0111 m / 0.066 deg, csm_info 0.0089 m / 0.022 deg; no scan rejected,
    none lost), bounded at the measurement plus 30 %. The fault-free, the same route (a copy without people, faults and clutter), seeds 1-5: csm 0.0090 m / 0.014 deg, csm_linefit 0.0081 m / 0.013 deg, icp_ransac 0.0101 m / 0.021 deg, csm_info 0.0088 m / 0.013 deg: with people csm_linefit
    is 1.10 / 1.50 of it and csm_info 1.01 / 1.72, within the issue's 3x. No variant but odometry
    may end a run lost.
  csm: {max_rmse_translation_m: 0.0134, max_rmse_rotation_deg: 0.0259, max_ended_lost: 0}
  csm_linefit: {max_rmse_translation_m: 0.0116, max_rmse_rotation_deg: 0.0253, max_ended_lost: 0}
  icp_ransac: {max_rmse_translation_m: 0.0145, max_rmse_rotation_deg: 0.0854, max_ended_lost: 0}
  csm_info: {max_rmse_translation_m: 0.0116, max_rmse_rotation_deg: 0.0292, max_ended_lost: 0}
