# Bounds that CI asserts on `hallway replay ../shared/datasets/intel` with every variant.
# The replay is deterministic (no wall-clock figure is bounded), so the margin only absorbs small
# changes of the localizer code; bounds are never loosened to make a run pass.
#
# Measured 2026-12-15 (LocalizerConfig defaults, map 0.05 m from the even keyframes):
#   odometry     APE 25.8575 m 102.774 deg, relations 7.3702 m 39.166 deg, matching rate 0.056, rejected 0, lost 0
#   csm          APE 0.0373 m 0.612 deg, relations 0.0236 m 0.311 deg, matching rate 0.961, rejected 0, lost 0
#   csm_linefit  APE 0.0403 m 0.677 deg, relations 0.0242 m 0.387 deg, matching rate 0.955, rejected 0, lost 0
#   icp_ransac   APE 0.0576 m 0.871 deg, relations 0.0278 m 0.445 deg, matching rate 0.946, rejected 21, lost 3
#   csm_info     APE 0.0483 m 0.666 deg, relations 0.0256 m 0.345 deg, matching rate 0.952, rejected 0, lost 0
dataset: intel
margin: "Set from the measurement of 2026-12-15: accuracy bounds = measured x 1.25, matching rate >= measured - 0.05; every variant scores every relation it scored then."
odometry:
  min_relations_count: 2984
csm:
  min_relations_count: 2984
  max_ape_rmse_translation_m: 0.0467
  max_ape_rmse_rotation_deg: 0.765
  max_relations_translation_mean_m: 0.0295
  max_relations_rotation_mean_deg: 0.388
  min_matching_rate: 0.911
csm_linefit:
  min_relations_count: 2984
  max_ape_rmse_translation_m: 0.0504
  max_ape_rmse_rotation_deg: 0.846
  max_relations_translation_mean_m: 0.0302
  max_relations_rotation_mean_deg: 0.484
  min_matching_rate: 0.905
icp_ransac:
  min_relations_count: 2984
  max_ape_rmse_translation_m: 0.0719
  max_ape_rmse_rotation_deg: 1.09
  max_relations_translation_mean_m: 0.0347
  max_relations_rotation_mean_deg: 0.556
  min_matching_rate: 0.896
csm_info:
  min_relations_count: 2984
  max_ape_rmse_translation_m: 0.0603
  max_ape_rmse_rotation_deg: 0.833
  max_relations_translation_mean_m: 0.0321
  max_relations_rotation_mean_deg: 0.432
  min_matching_rate: 0.902
