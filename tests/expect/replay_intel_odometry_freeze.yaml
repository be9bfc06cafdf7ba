# Bounds that CI asserts on `hallway replay ../shared/datasets/intel` --variants csm,csm_linefit,csm_info
# --odometry-freeze 900,910 (the odometry reports no motion for 10 s while the robot drives on).
# Each CSM variant loses the track once at the end of the freeze and must take the right fix: its
# whole-map search may join only scans whose odometry was trusted (localizer/tracking.h,
# RecoveryConfig). Joining the frozen history instead gave csm and csm_linefit a fix 14 m off,
# held for 80 s (APE 2.30 m, max 17 m).
# Measured 2026-12-21:
#   csm          APE 0.0448 m, max 0.690 m, lost 1, relocalizations 1
#   csm_linefit  APE 0.0457 m, max 0.690 m, lost 1, relocalizations 1
#   csm_info     APE 0.0501 m, max 0.692 m, lost 1, relocalizations 1
# The max is the freeze's own stretch, before the fix.
dataset: intel
margin: "Set from the measurement of 2026-12-21: APE bounds = measured x 1.25 (the largest error x 1.25); lost at most the measured count."
csm:
  max_ape_rmse_translation_m: 0.056
  max_ape_max_translation_m: 0.87
  max_tracking_lost_episodes: 1
csm_linefit:
  max_ape_rmse_translation_m: 0.058
  max_ape_max_translation_m: 0.87
  max_tracking_lost_episodes: 1
csm_info:
  max_ape_rmse_translation_m: 0.063
  max_ape_max_translation_m: 0.87
  max_tracking_lost_episodes: 1
