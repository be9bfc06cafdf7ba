# The kidnapped robot along the flagship corridor: carried along the corridor's axis, keeping its
# heading, so that the scan right after the kidnap looks much like the one the prediction expects.
# Only the doors, doorways and extinguishers tell the places apart; the honest outcome is a short
# confident error or an ambiguous search until one comes into view.
description: >
  The flagship corridor driven there and back with three kidnaps along its axis (heading kept),
  where one place looks much like another until a door or an extinguisher comes into view.
world: ../worlds/corridor70.yaml
seed: 1
seeds: 5
start: [1.0, 0.0, 0.0]
route:
  speed_mps: 0.5
  waypoints: [[68.5, 0.0], [1.5, 0.0]]
kidnap:
  - {at_s: 30.0, pose: [40.0, 0.0, 0.0]}     # x ~ 16 -> 40, heading east
  - {at_s: 60.0, pose: [28.0, 0.0, 0.0]}     # x ~ 55 -> 28, heading east
  - {at_s: 150.0, pose: [30.0, 0.0, 180.0]}  # x ~ 67 westward (after the turn) -> 30, heading west
localizer:
  recovery: {check_every_scans: 25}  # the whole-map search challenges a tracking variant once a second
# icp_ransac has no whole-map search (localizer/variants.cpp): a kidnap strands it, and its wide
# local search while lost costs 10 ms per scan, so it is left out here.
variants: [odometry, csm, csm_linefit, csm_info]
expect:
  margin: >
    Measured on 2026-12-15 over seeds 1-5 (15 kidnaps per variant): csm 4.925 m / 0.022 deg,
    csm_linefit 4.925 m / 0.020 deg, csm_info 4.923 m / 0.019 deg RMSE over all time; every kidnap
    detected and recovered within 2 s (median 2.0 s: a check once a second finds the robot, and
    the next one must confirm it), longest confident wrong stretch 1.92 s,
    no fix to a wrong place. RMSE and times are bounded at the measurement plus 30 %, the
    unrecovered fraction at 0.10, a confident wrong pose at the issue's 5 s and a wrong fix at 2 s.
  csm: {max_rmse_translation_m: 6.40, max_rmse_rotation_deg: 0.0287, max_kidnap_unrecovered: 0.10,
        max_kidnap_median_recovery_s: 2.6, max_confident_wrong_s: 5.0, max_wrong_fix_s: 2.0}
  csm_linefit: {max_rmse_translation_m: 6.40, max_rmse_rotation_deg: 0.0260, max_kidnap_unrecovered: 0.10,
                max_kidnap_median_recovery_s: 2.6, max_confident_wrong_s: 5.0, max_wrong_fix_s: 2.0}
  csm_info: {max_rmse_translation_m: 6.40, max_rmse_rotation_deg: 0.0247, max_kidnap_unrecovered: 0.10,
             max_kidnap_median_recovery_s: 2.6, max_confident_wrong_s: 5.0, max_wrong_fix_s: 2.0}
