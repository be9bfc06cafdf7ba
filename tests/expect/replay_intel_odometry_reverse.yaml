# Bounds that CI asserts on `hallway replay ../shared/datasets/intel` --variants csm,csm_linefit,csm_info
# --odometry-reverse 600,630 (the odometry reports the translation with the wrong sign for 30 s).
# The odometry check must notice (more suspect episodes than the clean log's 7, 9 and 12), the
# CSM variants must hold the track without being lost, and no pose may be 0.5 m off.
# Measured 2026-12-20 (defaults: prior_cap_sigma 4, odometry check with its fit test):
#   csm          APE 0.0376 m, max 0.159 m, lost 0, suspect episodes 19 (194 scans)
#   csm_linefit  APE 0.0409 m, max 0.173 m, lost 0, suspect episodes 21 (219 scans)
#   csm_info     APE 0.0474 m, max 0.147 m, lost 0, suspect episodes 24 (254 scans)
dataset: intel
margin: "Set from the measurement of 2026-12-20: APE bounds = measured x 1.25 (the largest error x 1.25, at most 0.5 m); lost exact; suspect episodes at least the clean count + 1."
csm:
  max_ape_rmse_translation_m: 0.047
  max_ape_max_translation_m: 0.2
  max_tracking_lost_episodes: 0
  min_tracking_odometry_suspect_episodes: 8
csm_linefit:
  max_ape_rmse_translation_m: 0.052
  max_ape_max_translation_m: 0.22
  max_tracking_lost_episodes: 0
  min_tracking_odometry_suspect_episodes: 10
csm_info:
  max_ape_rmse_translation_m: 0.06
  max_ape_max_translation_m: 0.19
  max_tracking_lost_episodes: 0
  min_tracking_odometry_suspect_episodes: 13
