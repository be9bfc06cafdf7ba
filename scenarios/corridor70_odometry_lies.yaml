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
    Measured on 2026-12-21 over seeds 1-3, after the simulator's noise generator and ray caster
    changed every reading (issue 27 item 6): csm 0.0739 m / 0.021 deg, csm_linefit 0.316 m /
    0.026 deg, icp_ransac 0.0132 m / 0.021 deg, csm_info 0.110 m / 0.020 deg; bounded at the
    measurement plus 30 %. Seed by seed csm is 0.196 / 0.013 / 0.013 m: with seed 1's draws the
    freeze (80-85 s) leaves csm 0.64 m behind for 30 s, because the fit falls a little per scan and
    check 3's running norm follows it down. A norm that also follows slowly (judging a drop against
    the higher of the two) brings every variant to 0.012-0.013 m on all three seeds, but moves
    csm_linefit on ACES under --range-max 8 from 0.07 to 0.18 m, so it is not taken. On the old
    draws (2026-12-20) csm was 0.0131 m; csm_linefit and csm_info, which fuse the match with the
    prediction, kept 0.11-0.15 m then too.
  csm: {max_rmse_translation_m: 0.096, max_rmse_rotation_deg: 0.0273, max_ended_lost: 0}
  csm_linefit: {max_rmse_translation_m: 0.41, max_rmse_rotation_deg: 0.034, max_ended_lost: 0}
  icp_ransac: {max_rmse_translation_m: 0.0172, max_rmse_rotation_deg: 0.027, max_ended_lost: 0}
  csm_info: {max_rmse_translation_m: 0.143, max_rmse_rotation_deg: 0.0263, max_ended_lost: 0}
