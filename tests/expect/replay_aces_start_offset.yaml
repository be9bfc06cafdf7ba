# Bounds that CI asserts on `hallway replay ../shared/datasets/aces` --variants csm,csm_linefit,csm_info --start-offset 1,0,20 (the start pose 1 m and 20 deg off).
# The replay is deterministic (no wall-clock figure is bounded), so the margin only absorbs small
# changes of the localizer code; bounds are never loosened to make a run pass.
# Loss and recovery: from a start 1 m and 20 deg off, each variant rejects its first matches, is lost
# once (after 10 rejections) and is found again after at most 10 lost scans (measured: 5 for each:
# three wide matches that agree through the odometry, after two that did not pass), then tracks the
# rest of the log.
#
# Measured 2026-12-15 (LocalizerConfig defaults, map 0.05 m from the even keyframes):
#   csm          APE 0.0897 m 1.620 deg, relations 0.0414 m 0.371 deg, matching rate 0.892, rejected 18, lost 5
#   csm_linefit  APE 0.0901 m 1.767 deg, relations 0.0418 m 0.549 deg, matching rate 0.882, rejected 20, lost 5
#   csm_info     APE 0.0940 m 1.629 deg, relations 0.0419 m 0.373 deg, matching rate 0.886, rejected 15, lost 5
dataset: aces
margin: "Set from the measurement of 2026-12-15: accuracy bounds = measured x 1.25, matching rate >= measured - 0.05; every variant scores every relation it scored then."
csm:
  max_tracking_lost_episodes: 1
  max_tracking_lost_scans: 10
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.112
  max_ape_rmse_rotation_deg: 2.03
  max_relations_translation_mean_m: 0.0517
  max_relations_rotation_mean_deg: 0.464
  min_matching_rate: 0.842
csm_linefit:
  max_tracking_lost_episodes: 1
  max_tracking_lost_scans: 10
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.113
  max_ape_rmse_rotation_deg: 2.21
  max_relations_translation_mean_m: 0.0522
  max_relations_rotation_mean_deg: 0.686
  min_matching_rate: 0.832
csm_info:
  max_tracking_lost_episodes: 1
  max_tracking_lost_scans: 10
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.118
  max_ape_rmse_rotation_deg: 2.04
  max_relations_translation_mean_m: 0.0524
  max_relations_rotation_mean_deg: 0.466
  min_matching_rate: 0.836
