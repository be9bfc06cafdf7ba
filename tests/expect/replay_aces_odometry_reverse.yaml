# Bounds that CI asserts on `hallway replay ../shared/datasets/aces` --variants csm,csm_linefit,csm_info
# --odometry-reverse 300,330 (the odometry reports the translation with the wrong sign for 30 s).
# The odometry check must notice (more suspect episodes than the clean log's 10, 9 and 13), the
# CSM variants must hold the track without being lost, and no pose may be 0.5 m off.
# Measured 2026-12-20 (defaults: prior_cap_sigma 4, odometry check with its fit test):
#   csm          APE 0.055 m, max 0.229 m, lost 0, suspect episodes 12 (137 scans)
#   csm_linefit  APE 0.0593 m, max 0.285 m, lost 0, suspect episodes 11 (127 scans)
#   csm_info     APE 0.0593 m, max 0.269 m, lost 0, suspect episodes 15 (168 scans)
dataset: aces
margin: "Set from the measurement of 2026-12-20: APE bounds = measured x 1.25 (the largest error x 1.25, at most 0.5 m); lost exact; suspect episodes at least the clean count + 1."
csm:
  max_ape_rmse_translation_m: 0.069
  max_ape_max_translation_m: 0.29
  max_tracking_lost_episodes: 0
  min_tracking_odometry_suspect_episodes: 11
csm_linefit:
  max_ape_rmse_translation_m: 0.075
  max_ape_max_translation_m: 0.36
  max_tracking_lost_episodes: 0
  min_tracking_odometry_suspect_episodes: 10
csm_info:
  max_ape_rmse_translation_m: 0.075
  max_ape_max_translation_m: 0.34
  max_tracking_lost_episodes: 0
  min_tracking_odometry_suspect_episodes: 14
