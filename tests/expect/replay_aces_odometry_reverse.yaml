# Bounds that CI asserts on `hallway replay ../shared/datasets/aces` --variants csm,csm_linefit,csm_info
# --odometry-reverse 300,330 (the odometry reports the translation with the wrong sign for 30 s).
# The odometry check must notice (more suspect episodes than the clean log's 9, 10 and 12), the
# CSM variants must hold the track without being lost, and no pose may be 0.5 m off.
# Measured 2026-12-20 with the defaults' angles exact (deg_to_rad(45) for 0.785398, ...):
#   csm          APE 0.0552 m, max 0.229 m, lost 0, suspect episodes 10 (116 scans)
#   csm_linefit  APE 0.0591 m, max 0.285 m, lost 0, suspect episodes 12 (136 scans)
#   csm_info     APE 0.0596 m, max 0.269 m, lost 0, suspect episodes 14 (158 scans)
# (before the exact angles: suspect episodes 12, 11, 15 against clean 10, 9, 13)
dataset: aces
margin: "Set from the measurement of 2026-12-20: APE bounds = measured x 1.25 (the largest error x 1.25, at most 0.5 m); lost exact; suspect episodes at least the clean count + 1."
csm:
  max_ape_rmse_translation_m: 0.069
  max_ape_max_translation_m: 0.29
  max_tracking_lost_episodes: 0
  min_tracking_odometry_suspect_episodes: 10
csm_linefit:
  max_ape_rmse_translation_m: 0.075
  max_ape_max_translation_m: 0.36
  max_tracking_lost_episodes: 0
  min_tracking_odometry_suspect_episodes: 11
csm_info:
  max_ape_rmse_translation_m: 0.075
  max_ape_max_translation_m: 0.34
  max_tracking_lost_episodes: 0
  min_tracking_odometry_suspect_episodes: 13
