# Bounds that CI asserts on `hallway replay ../shared/datasets/aces --unknown-start` with the
# CSM-based variants (the ones with a whole-map search): the first whole-map fix within 10 s of log
# time, then the APE, relation and matching-rate bounds of the known start
# (tests/expect/replay_aces.yaml, copied unchanged; the figures are scored from each variant's first
# fix on).
#
# Measured 2026-12-15: csm, csm_linefit, csm_info fix on the first scan (first_fix_s 0), then
#   csm APE 0.0563 m 0.863 deg, csm_linefit 0.0570 m 1.112 deg, csm_info 0.0631 m 0.873 deg.
dataset: aces
margin: "The known start's bounds (replay_aces.yaml); the first fix at the issue's 10 s."
csm:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0702
  max_ape_rmse_rotation_deg: 1.08
  max_relations_translation_mean_m: 0.0517
  max_relations_rotation_mean_deg: 0.462
  min_matching_rate: 0.843
  max_tracking_first_fix_s: 10
csm_linefit:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0713
  max_ape_rmse_rotation_deg: 1.39
  max_relations_translation_mean_m: 0.0523
  max_relations_rotation_mean_deg: 0.685
  min_matching_rate: 0.834
  max_tracking_first_fix_s: 10
csm_info:
  min_relations_count: 1277
  max_ape_rmse_translation_m: 0.0787
  max_ape_rmse_rotation_deg: 1.09
  max_relations_translation_mean_m: 0.0525
  max_relations_rotation_mean_deg: 0.465
  min_matching_rate: 0.837
  max_tracking_first_fix_s: 10
