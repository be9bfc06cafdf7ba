# Bounds that CI asserts on `hallway replay ../shared/datasets/aces` with every variant.
# The replay is deterministic (no wall-clock figure is bounded), so the margin only absorbs small
# changes of the localizer code; bounds are never loosened to make a run pass.
#
# Measured 2026-12-15 (LocalizerConfig defaults, map 0.05 m from the even keyframes):
#   odometry     APE 9.8986 m 31.002 deg, relations 0.5502 m 2.331 deg, matching rate 0.046, rejected 0, lost 0
#   csm          APE 0.0658 m 0.877 deg, relations 0.0419 m 0.376 deg, matching rate 0.883, rejected 9, lost 0
#   csm_linefit  APE 0.0689 m 1.127 deg, relations 0.0421 m 0.546 deg, matching rate 0.873, rejected 11, lost 0
#   icp_ransac   APE 0.2154 m 0.869 deg, relations 0.0476 m 0.596 deg, matching rate 0.854, rejected 72, lost 117
#   csm_info     APE 0.0629 m 0.875 deg, relations 0.0420 m 0.372 deg, matching rate 0.887, rejected 6, lost 0
dataset: aces
margin: "Set from the measurement of 2026-12-15: accuracy bounds = measured x 1.25, matching rate >= measured - 0.05; every variant scores every relation it scored then."
odometry:
  min_relations_count: 1277
csm:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0823
  max_ape_rmse_rotation_deg: 1.1
  max_relations_translation_mean_m: 0.0524
  max_relations_rotation_mean_deg: 0.471
  min_matching_rate: 0.833
csm_linefit:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0861
  max_ape_rmse_rotation_deg: 1.41
  max_relations_translation_mean_m: 0.0526
  max_relations_rotation_mean_deg: 0.682
  min_matching_rate: 0.823
icp_ransac:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.269
  max_ape_rmse_rotation_deg: 1.09
  max_relations_translation_mean_m: 0.0595
  max_relations_rotation_mean_deg: 0.745
  min_matching_rate: 0.804
csm_info:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0787
  max_ape_rmse_rotation_deg: 1.09
  max_relations_translation_mean_m: 0.0525
  max_relations_rotation_mean_deg: 0.465
  min_matching_rate: 0.837
