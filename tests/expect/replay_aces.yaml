# Bounds that CI (CTest replay_aces) asserts on `hallway replay ../shared/datasets/aces` with every
# variant. The replay is deterministic (no wall-clock figure is bounded), so the margin only absorbs
# small changes of the localizer code; bounds are never loosened to make a run pass.
#
# Measured 2026-12-14 (LocalizerConfig defaults, map 0.05 m from the even keyframes):
#   csm_info     APE 0.0729 m 0.817 deg, relations 0.0434 m 0.571 deg, matching rate 0.785
#   csm, csm_linefit, icp_ransac lose track in the first long corridor (about scan 390) and are
#   not bounded on accuracy: their errors are those of a lost tracker (tens of metres).
dataset: aces
margin: "Set from the measurement of 2026-12-14: accuracy bounds = measured x 1.25, matching rate >= measured - 0.05; every variant must score the 1277 relations inside the replay."
odometry:
  min_relations_count: 1277
csm:
  min_relations_count: 1277
csm_linefit:
  min_relations_count: 1277
icp_ransac:
  min_relations_count: 1277
csm_info:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.091
  max_ape_rmse_rotation_deg: 1.02
  max_relations_translation_mean_m: 0.054
  max_relations_rotation_mean_deg: 0.71
  min_matching_rate: 0.735
