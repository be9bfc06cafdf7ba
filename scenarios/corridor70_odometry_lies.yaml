# The odometry lies in the flagship corridor (issue 22, item 3): the robot drives there and back
# while its odometry reports the translation with the wrong sign for 10 s (as a driver that lost a
# sign while reversing), reports no motion for 5 s (a stalled encoder) and jumps once by 0.5 m and
# 10 deg (a reset). The scan is what the localizers have against it: where the corridor is bare
# along its axis, no scan can tell, and that is what the bounds measure.
description: >
  corridor70 there and back with the odometry reversed for 10 s, frozen for 5 s and one jump of
  0.5 m and 10 deg.
world: ../worlds/corridor70.yaml
seed: 1
seeds: 3
start: [1.0, 0.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[68.5, 0.0], [1.5, 0.0]]
faults:
  odometry_lie:
    - {at_s: 30.0, duration_s: 10.0, mode: reverse}  # x = 16 to 21
    - {at_s: 80.0, duration_s: 5.0, mode: freeze}    # x = 41 to 43
  odometry_jump:
    - {at_s: 120.0, step: [0.5, 0.0, 10.0]}          # x = 61
variants: [odometry, csm, csm_linefit, icp_ransac, csm_info]
expect:
  margin: >
    Measured on 2026-12-20 over seeds 1-3 (prior_cap_sigma 4, the odometry check on): csm 2.900 m /
    0.294 deg, csm_linefit 10.656 m / 0.407 deg, icp_ransac 0.0686 m / 0.023 deg, csm_info 10.625 m /
    0.471 deg; bounded at the measurement plus 30 %. These record a failure, not a success: along
    this bare corridor the scan has no along-axis information, so the CSM variants' odometry check
    sees no disagreement while the odometry reverses, and the belief ends 10 m behind (the
    corridor then looks the same, and the prior holds it there). icp_ransac holds because its
    overconfident ICP covariance disagrees with the odometry at once, and while suspect it takes
    the CSM search with the widened prior. Issue 22 stays open on this.
  csm: {max_rmse_translation_m: 3.77, max_rmse_rotation_deg: 0.382, max_ended_lost: 0}
  csm_linefit: {max_rmse_translation_m: 13.9, max_rmse_rotation_deg: 0.529, max_ended_lost: 0}
  icp_ransac: {max_rmse_translation_m: 0.0892, max_rmse_rotation_deg: 0.0299, max_ended_lost: 0}
  csm_info: {max_rmse_translation_m: 13.8, max_rmse_rotation_deg: 0.612, max_ended_lost: 0}
