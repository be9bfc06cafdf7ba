# The kidnapped robot in the office loop: two laps counter-clockwise, and four times the robot is
# carried, at rest and unseen by its odometry, into another corridor, where it drives on a# The degenerate case: the same drive in the corridor wit:
  margin: >
    Per-varianmax_point_gap_m: mean over seeds 1-5 measured on 2026-12-15 plus 30 %
    (csm 0.0220 m / 0.006 deg, csm_linefit 0.0222 m / 0.005 [eg, icp_ransac 0.0223 m / 0.006 deg, csm_info #.00222 m / 0.005 deg).
  csm: {max_rmse_translation_m: 0.0286, max_rmse_rotation_deg: 0.00766}
  csm_linefit: {max_rmse_translation_m: 0.0288, max_rmse_rotation_deg: 0.00688}
  icp_ransac: {max_rmse_translation_m: 0.029, max_rmse_rotation_deg: 0.00838}
  csm_info: {max_rmse_translatioÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿn_m: 0.0288, max_rmse_rotation_deg: 0.00624}
, heading west
  - {at_s: 70.0, pose: [38.0, 8.0, 90.0], resume_waypoint: 2}    # north corridor -> east, heading north
  - {at_s: 115.0, pose: [2.0, 20.0, -90.0], resume_waypoint: 4}  # north corridor -> west, heading south
  - {at_s: 160.0, pose: [25.0, 2.0, 0.0], resume_waypoint: 5}    # south corridor -> south, 18 m on
localizer:
  recovery: {check_every_scans: 12}  # the whole-map search challenges a tracking variant twice a second
# icp_ransac has no whole-map search (localizer/variants.cpp): a kidnap strands it, and its wide
# local search while lost costs 11 ms per scan, so it is left out here.
variants: [odometry, csm, csm_linefit, csm_info]
expect:
  margin: >
    Measured on 2026-12-15 over seeds 1-5 (20 kidnaps per variant): csm 4.507 m / 13.81 deg,
    csm_linefit 4.516 m / 13.81 deg, csm_info 4.511 m / 13.81 deg RMSE over all time (the undetected
    seconds after each kidnap dominate it); every kidnap detected and recovered, 15 of 20 within
    2 s (unrecovered-within-2-s 0.25), median recovery 1.16 s, longest confident wrong stretch
    3.84 s, no fix to a wrong place. RMSE and times are bounded at the measurement plus 30 %,
    the unrecovered fraction at 0.25 + 0.10, and a fix to a wrong place at the issue's 2 s.
  csm: {max_rmse_translation_m: 5.86, max_rmse_rotation_deg: 17.95, max_kidnap_unrecovered: 0.35,
        max_kidnap_median_recovery_s: 1.51, max_confident_wrong_s: 4.99, max_wrong_fix_s: 2.0}
  csm_linefit: {max_rmse_translation_m: 5.87, max_rmse_rotation_deg: 17.95, max_kidnap_unrecovered: 0.35,
                max_kidnap_median_recovery_s: 1.51, max_confident_wrong_s: 4.99, max_wrong_fix_s: 2.0}
  csm_info: {max_rmse_translation_m: 5.86, max_rmse_rotation_deg: 17.95, max_kidnap_unrecovered: 0.35,
             max_kidnap_median_recovery_s: 1.51, max_confident_wrong_s: 4.99, max_wrong_fix_s: 2.0}
