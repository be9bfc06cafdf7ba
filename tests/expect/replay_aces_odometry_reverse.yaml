# Bounds that CI asserts on `hallway replay ../shared/datasets/aces` --variants csm,csm_linefit,csm_info
# --odometry-reverse 300,330 (the odometry reports the translation with the wrong sign for 30 s).
# The odometry check must notice (more suspect episodes than the clean log's 11, 9 and 11), the
# CSM variants must hold the track without being lost, and no pose may be 0.5 m off.
# Measured 2026-12-21, after the refinement's sharper smear and wider reach (issue 27 item 1):
#   csm          APE 0.0507 m, max 0.232 m, lost 0, suspect episodes 12
#   csm_linefit  APE 0.0530 m, max 0.293 m, lost 0, suspect episodes 10
#   csm_info     APE 0.0569 m, max 0.244 m, lost 0, suspect episodes 12
# (2026-12-20, before: APE 0.0552 / 0.0591 / 0.0596 m, suspect episodes 10, 12, 14 against clean
# 9, 10, 12)
dataset: aces
margin: "Set from the measurement of 2026-12-21: APE bounds = measured x 1.25 (the largest error x 1.25, at most 0.5 m); lost exact; suspect episodes at least the clean count + 1."
csm:
  max_ape_rmse_translation_m: 0.064
  max_ape_max_translation_m: 0.29
  max_tracking_lost_episodes: 0
  min_tracking_odometry_suspect_episodes: 12
csm_linefit:
  max_ape_rmse_translation_m: 0.067
  max_ape_max_translation_m: 0.37
  max_tracking_lost_episodes: 0
  min_tracking_odometry_suspect_episodes: 10
csm_info:
  max_ape_rmse_translation_m: 0.072
  max_ape_max_translation_m: 0.31
  max_tracking_lost_episodes: 0
  min_tracking_odometry_suspect_episodes: 12
