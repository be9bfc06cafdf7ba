# The odometry lies in the flagship corridor: the robot drives there and back while its odometry
# reports the translation with the wrong sign for 10 s (as a driver that lost a sign while
# reversing), reports no motion for 5 s (a stalled encoder) and jumps once by 0.5 m and 10 deg (a
# reset). The scan is what the localizers have against it: where it fits worse than usual at the
# prediction and as usual elsewhere, the odometry is suspect (localizer/tracking.h).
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
    Measured on 2026-12-20 over seeds 1-3 (prior_cap_sigma 4, the odometry check with its fit test):
    csm 0.0131 m / 0.017 deg, csm_linefit 0.149 m / 0.021 deg, icp_ransac 0.0317 m / 0.021 deg,
    csm_info 0.111 m / 0.020 deg; bounded at the measurement plus 30 %. Before the fit test (the
    check judged by distance alone) csm ended 2.90 m and csm_linefit and csm_info 10.6 m behind: the
    prior held the match where the reversed odometry put it. Now the scan's worse fit there, and its
    usual fit where the robot is, make the odometry suspect at once. csm_linefit and csm_info,
    which fuse the match with the prediction, keep 0.11-0.15 m (not yet traced; csm's 0.013 m says
    the scan can tell).
  csm: {max_rmse_translation_m: 0.017, max_rmse_rotation_deg: 0.0223, max_ended_lost: 0}
  csm_linefit: {max_rmse_translation_m: 0.195, max_rmse_rotation_deg: 0.0279, max_ended_lost: 0}
  icp_ransac: {max_rmse_translation_m: 0.0413, max_rmse_rotation_deg: 0.0277, max_ended_lost: 0}
  csm_info: {max_rmse_translation_m: 0.145, max_rmse_rotation_deg: 0.026, max_ended_lost: 0}
