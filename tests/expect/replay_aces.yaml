# Bounds that CI asserts on `hallway replay ../shared/datasets/aces` with every variant.
# The replay is deterministic (no wall-clock figure is bounded), so the margin only absorbs small
# changes of the localizer code; bounds are never loosened to make a run pass.
#
# Measured 2026-12-15 (LocalizerConfig defaults, map 0.05 m from the even keyframes):
#   odometry     APE 9.8986 m 31.002 deg, relations 0.5502 m 2.331 deg, matching rate 0.046, rejected 0, lost 0
#   csm          APE 0.0562 m 0.861 deg, relations 0.0413 m 0.370 deg, matching rate 0.893, rejected 9, lost 0
#   csm_linefit  APE 0.0570 m 1.111 deg, relations 0.0418 m 0.548 deg, matching rate 0.884, rejected 11, lost 0
#   icp_ransac   APE 0.2154 m 0.868 deg, relations 0.0477 m 0.596 deg, matching rate 0.854, rejected 72, lost 117
#   csm_info     APE 0.0629 m 0.875 deg, relations 0.0420 m 0.372 deg, matching rate 0.887, rejected 6, lost 0
dataset: aces
margin: "Set from the measurement of 2026-12-15: accuracy bounds = measured x 1.25, matching rate >= measured - 0.05; every variant scores every relation it scored then."
odometry:
  min_relations_count: 1277
csm:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0702
  max_ape_rmse_rotation_deg: 1.08
  max_relations_translation_mean_m: 0.0517
  max_relations_rotation_mean_deg: 0.462
  min_matching_rate: 0.843
csm_linefit:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0713
  max_ape_rmse_rotation_deg: 1.39
  max_relations_translation_mean_m: 0.0523
  max_relations_rotation_mean_deg: 0.685
  min_matching_rate: 0.834
icp_ransac:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.269
  max_ape_rmse_rotation_deg: 1.08
  max_relations_translation_mean_m: 0.0597
  max_relations_rotation_mean_deg: 0.745
  min_matching_rate: 0.804
csm_info:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0787
  max_ape_rmse_rotation_deg: 1.09
  max_relations_translation_mean_m: 0.0525
  max_relations_rotation_mean_deg: 0.465
  min_matching_rate: 0.837
