# Bounds that CI asserts on `hallway replay ../shared/datasets/aces` --variants csm_linefit,csm_info --beam-dropout 0.5 (each reading a no-return with probability 0.5, fault seed 1).
# The replay is deterministic (no wall-clock figure is bounded), so the margin only absorbs small
# changes of the localizer code; bounds are never loosened to make a run pass.
#
# Measured 2026-12-15 (LocalizerConfig defaults, map 0.05 m from the even keyframes):
#   csm_linefit  APE 0.0667 m 1.226 deg, relations 0.0432 m 0.739 deg, matching rate 0.862, rejected 5, lost 0
#   csm_info     APE 0.0635 m 0.889 deg, relations 0.0429 m 0.406 deg, matching rate 0.888, rejected 10, lost 0
dataset: aces
margin: "Set from the measurement of 2026-12-15: accuracy bounds = measured x 1.25, matching rate >= measured - 0.05; every variant scores every relation it scored then."
csm_linefit:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0834
  max_ape_rmse_rotation_deg: 1.53
  max_relations_translation_mean_m: 0.054
  max_relations_rotation_mean_deg: 0.923
  min_matching_rate: 0.812
csm_info:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0794
  max_ape_rmse_rotation_deg: 1.11
  max_relations_translation_mean_m: 0.0536
  max_relations_rotation_mean_deg: 0.508
  min_matching_rate: 0.838
