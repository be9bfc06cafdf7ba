# Bounds that CI asserts on `hallway replay ../shared/datasets/intel` --variants csm_linefit,csm_info --every 4 (every 4th scan, odometry unchanged).
# The replay is deterministic (no wall-clock figure is bounded), so the margin only absorbs small
# changes of the localizer code; bounds are never loosened to make a run pass.
#
# Measured 2026-12-15 (LocalizerConfig defaults, map 0.05 m from the even keyframes):
#   csm_linefit  APE 0.0484 m 1.020 deg, relations 0.0310 m 0.558 deg, matching rate 0.933, rejected 0, lost 0
#   csm_info     APE 0.0567 m 0.859 deg, relations 0.0344 m 0.397 deg, matching rate 0.930, rejected 0, lost 0
dataset: intel
margin: "Set from the measurement of 2026-12-15: accuracy bounds = measured x 1.25, matching rate >= measured - 0.05; every variant scores every relation it scored then."
csm_linefit:
  min_relations_count: 140
  max_ape_rmse_translation_m: 0.0605
  max_ape_rmse_rotation_deg: 1.28
  max_relations_translation_mean_m: 0.0388
  max_relations_rotation_mean_deg: 0.698
  min_matching_rate: 0.883
csm_info:
  min_relations_count: 140
  max_ape_rmse_translation_m: 0.0709
  max_ape_rmse_rotation_deg: 1.07
  max_relations_translation_mean_m: 0.043
  max_relations_rotation_mean_deg: 0.496
  min_matching_rate: 0.88
