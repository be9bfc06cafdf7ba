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
    Measured on 2026-12-21 over seeds 1-3, after the refinement's sharper smear and wider reach
    (issue 27 item 1): csm 0.0101 m / 0.0140 deg, csm_linefit 0.0112 m / 0.0132 deg, icp_ransac
    0.0193 m / 0.0208 deg, csm_info 0.0350 m / 0.0129 deg; bounded at the measurement plus 30 %.
    Seed by seed csm is 0.0101 / 0.0102 / 0.0101 m: the freeze (80-85 s) that left csm 0.64 m
    behind on seed 1 with the search's smear (csm 0.0739 m, csm_linefit 0.316 m, csm_info 0.110 m
    then) no longer happens on any seed (not traced scan by scan: the refined poses of the frozen
    stretch change, and with them what check 3 sees).
    icp_ransac, whose CSM runs only while lost or suspect, is 0.0124 / 0.0137 / 0.0320 m (it was
    0.0132 m over the three).
  csm: {max_rmse_translation_m: 0.0132, max_rmse_rotation_deg: 0.0182, max_ended_lost: 0}
  csm_linefit: {max_rmse_translation_m: 0.0146, max_rmse_rotation_deg: 0.0172, max_ended_lost: 0}
  icp_ransac: {max_rmse_translation_m: 0.0251, max_rmse_rotation_deg: 0.0271, max_ended_lost: 0}
  csm_info: {max_rmse_translation_m: 0.0455, max_rmse_rotation_deg: 0.0168, max_ended_lost: 0}
